#include "renderer/geometry/surface_hit.h"

#include <algorithm>
#include <cmath>

namespace bdlc {

Vec3 OffsetRayOrigin(const Vec3& p, const Vec3& err, const Vec3& n, const Vec3& dir) {
  // pbrt-v3 §3.9.5: move by the error bound projected on the normal.
  float d = Dot(Vec3(std::abs(n.x), std::abs(n.y), std::abs(n.z)), err);
  Vec3 offset = n * d;
  if (Dot(dir, n) < 0) offset = -offset;
  Vec3 o = p + offset;
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0) o[i] = std::nextafter(o[i], kInfinity);
    else if (offset[i] < 0) o[i] = std::nextafter(o[i], -kInfinity);
  }
  return o;
}

Vec3 TrianglePointError(const Vec3& p0, const Vec3& p1, const Vec3& p2, float b0, float b1,
                        float b2) {
  constexpr float kGamma = 64 * 0x1p-24f;
  auto max_abs = [](const Vec3& v) {
    return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
  };
  float e = kGamma * (std::abs(b0) * max_abs(p0) + std::abs(b1) * max_abs(p1) +
                      std::abs(b2) * max_abs(p2));
  return Vec3(e);
}

Vec3 SpherePointError(const Vec3& center, const Vec3& radial) {
  constexpr float kGamma5 = 5 * 0x1p-24f / (1 - 5 * 0x1p-24f);
  return Vec3(std::abs(center.x) + std::abs(radial.x), std::abs(center.y) + std::abs(radial.y),
              std::abs(center.z) + std::abs(radial.z)) *
         kGamma5;
}

Vec3 SurfaceHit::SpawnOrigin(const Vec3& dir) const { return OffsetRayOrigin(p, p_error, ng, dir); }

Ray SurfaceHit::SpawnRayTo(const Vec3& target) const {
  Vec3 o = SpawnOrigin(target - p);
  // Parametric: the direction is unnormalised, so 1 - ε stops a relative
  // distance ε short of the target at every scene scale.
  return Ray{o, target - o, 0, 1 - 1e-4f};
}

}  // namespace bdlc
