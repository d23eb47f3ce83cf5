#include "renderer/geometry/shape.h"

#include <algorithm>

namespace bdlc {

float TriangleMesh::TriangleArea(size_t tri) const {
  const Vec3& a = positions[indices[3 * tri]];
  const Vec3& b = positions[indices[3 * tri + 1]];
  const Vec3& c = positions[indices[3 * tri + 2]];
  return 0.5f * Length(Cross(b - a, c - a));
}

Bounds3 TriangleMesh::ComputeBounds() const {
  Bounds3 b;
  for (const Vec3& p : positions) b.Extend(p);
  return b;
}

void TriangleMesh::FlipNormals() {
  for (size_t t = 0; t < TriangleCount(); ++t) std::swap(indices[3 * t + 1], indices[3 * t + 2]);
  for (Vec3& n : normals) n = -n;
}

float Shape::Area() const {
  if (const Sphere* s = sphere()) return 4 * kPi * s->radius * s->radius;
  const TriangleMesh& m = *mesh();
  double area = 0;
  for (size_t t = 0; t < m.TriangleCount(); ++t) area += m.TriangleArea(t);
  return float(area);
}

Bounds3 Shape::ComputeBounds() const {
  if (const Sphere* s = sphere()) {
    Bounds3 b;
    b.Extend(s->center - Vec3(s->radius));
    b.Extend(s->center + Vec3(s->radius));
    return b;
  }
  return mesh()->ComputeBounds();
}

}  // namespace bdlc
