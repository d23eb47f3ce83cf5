// Affine/projective 4x4 transform in column-vector convention (p' = M p),
// the convention of Mitsuba's <matrix value="..."/> (row-major text).
#pragma once

#include <array>

#include "renderer/core/vec.h"

namespace bdlc {

class Transform {
 public:
  using Matrix = std::array<std::array<double, 4>, 4>;

  Transform();  // identity
  explicit Transform(const Matrix& m);

  static Transform Translate(const Vec3& d);
  static Transform Scale(const Vec3& s);
  // Rotation by `degrees` about `axis` (right-handed, as in Mitsuba).
  static Transform Rotate(const Vec3& axis, float degrees);
  // Camera-to-world: +z looks from `origin` to `target`, +y is `up`. Mitsuba's
  // convention, which makes +x point left in the image.
  static Transform LookAt(const Vec3& origin, const Vec3& target, const Vec3& up);

  // this * other: `other` applies first.
  Transform operator*(const Transform& other) const;
  Transform Inverse() const;
  const Matrix& matrix() const { return m_; }
  // True when the determinant is zero or not finite.
  bool IsSingular() const;
  // True when the transform flips orientation (negative determinant).
  bool SwapsHandedness() const;

  Vec3 Point(const Vec3& p) const;
  Vec3 Vector(const Vec3& v) const;
  // Normals transform by the inverse transpose; the result is not normalised.
  Vec3 Normal(const Vec3& n) const;

 private:
  Matrix m_, inv_;
  bool has_inverse_ = true;
};

}  // namespace bdlc
