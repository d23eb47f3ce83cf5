#include "renderer/core/transform.h"

#include <cmath>

#include <Imath/ImathMatrix.h>

namespace bdlc {
namespace {

Transform::Matrix Identity() {
  Transform::Matrix m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1;
  return m;
}

Transform::Matrix Multiply(const Transform::Matrix& a, const Transform::Matrix& b) {
  Transform::Matrix r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

// Imath stores row vectors (p' = p M), so our matrix is its transpose.
Imath::M44d ToImath(const Transform::Matrix& m) {
  Imath::M44d r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[j][i] = m[i][j];
  return r;
}
Transform::Matrix FromImath(const Imath::M44d& m) {
  Transform::Matrix r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[i][j] = m[j][i];
  return r;
}

}  // namespace

Transform::Transform() : m_(Identity()), inv_(Identity()) {}

Transform::Transform(const Matrix& m) : m_(m) {
  Imath::M44d im = ToImath(m);
  double det = im.determinant();
  has_inverse_ = std::isfinite(det) && det != 0;
  inv_ = has_inverse_ ? FromImath(im.inverse()) : Identity();
}

Transform Transform::Translate(const Vec3& d) {
  Matrix m = Identity();
  m[0][3] = d.x;
  m[1][3] = d.y;
  m[2][3] = d.z;
  return Transform(m);
}

Transform Transform::Scale(const Vec3& s) {
  Matrix m = Identity();
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return Transform(m);
}

Transform Transform::Rotate(const Vec3& axis, float degrees) {
  double len = std::sqrt(double(axis.x) * axis.x + double(axis.y) * axis.y +
                         double(axis.z) * axis.z);
  double x = axis.x / len, y = axis.y / len, z = axis.z / len;
  double theta = degrees * M_PI / 180.0;
  double s = std::sin(theta), c = std::cos(theta), t = 1 - c;
  Matrix m = Identity();
  m[0][0] = x * x * t + c;
  m[0][1] = x * y * t - z * s;
  m[0][2] = x * z * t + y * s;
  m[1][0] = y * x * t + z * s;
  m[1][1] = y * y * t + c;
  m[1][2] = y * z * t - x * s;
  m[2][0] = z * x * t - y * s;
  m[2][1] = z * y * t + x * s;
  m[2][2] = z * z * t + c;
  return Transform(m);
}

Transform Transform::LookAt(const Vec3& origin, const Vec3& target, const Vec3& up) {
  Vec3 dir = Normalize(target - origin);
  Vec3 left = Cross(Normalize(up), dir);
  float left_len = Length(left);
  left = left / left_len;
  Vec3 new_up = Cross(dir, left);
  Matrix m = Identity();
  for (int r = 0; r < 3; ++r) {
    m[r][0] = left[r];
    m[r][1] = new_up[r];
    m[r][2] = dir[r];
    m[r][3] = origin[r];
  }
  return Transform(m);
}

Transform Transform::operator*(const Transform& o) const { return Transform(Multiply(m_, o.m_)); }

Transform Transform::Inverse() const { return Transform(inv_); }

bool Transform::IsSingular() const { return !has_inverse_; }

bool Transform::SwapsHandedness() const {
  double det = m_[0][0] * (m_[1][1] * m_[2][2] - m_[1][2] * m_[2][1]) -
               m_[0][1] * (m_[1][0] * m_[2][2] - m_[1][2] * m_[2][0]) +
               m_[0][2] * (m_[1][0] * m_[2][1] - m_[1][1] * m_[2][0]);
  return det < 0;
}

Vec3 Transform::Point(const Vec3& p) const {
  double r[4];
  for (int i = 0; i < 4; ++i) r[i] = m_[i][0] * p.x + m_[i][1] * p.y + m_[i][2] * p.z + m_[i][3];
  double w = r[3] == 0 ? 1 : r[3];
  return Vec3(float(r[0] / w), float(r[1] / w), float(r[2] / w));
}

Vec3 Transform::Vector(const Vec3& v) const {
  return Vec3(float(m_[0][0] * v.x + m_[0][1] * v.y + m_[0][2] * v.z),
              float(m_[1][0] * v.x + m_[1][1] * v.y + m_[1][2] * v.z),
              float(m_[2][0] * v.x + m_[2][1] * v.y + m_[2][2] * v.z));
}

Vec3 Transform::Normal(const Vec3& n) const {
  return Vec3(float(inv_[0][0] * n.x + inv_[1][0] * n.y + inv_[2][0] * n.z),
              float(inv_[0][1] * n.x + inv_[1][1] * n.y + inv_[2][1] * n.z),
              float(inv_[0][2] * n.x + inv_[1][2] * n.y + inv_[2][2] * n.z));
}

}  // namespace bdlc
