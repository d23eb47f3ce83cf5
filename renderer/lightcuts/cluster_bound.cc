#include "renderer/lightcuts/cluster_bound.h"

#include <cmath>

namespace bdlc {

Cone DirectionConeToCluster(const Vec3& x, const LightNode& n) {
  Vec3 center = n.lo * 0.5f + n.hi * 0.5f;
  float radius = 0.5f * Length(n.hi - n.lo);
  if (n.infinite) {
    // Unit directions inside a box of centre c and half-diagonal r: within
    // asin(r / |c|) of c when |c| > r.
    float len = Length(center);
    if (!(len > radius)) return {Vec3(0, 0, 1), kPi};
    return {center / len, std::asin(std::min(1.f, radius / len)) * 1.0001f + 1e-6f};
  }
  Vec3 d = center - x;
  float dist = Length(d);
  if (!(dist > radius)) return {Vec3(0, 0, 1), kPi};
  return {d / dist, std::asin(std::min(1.f, radius / dist)) * 1.0001f + 1e-6f};
}

float MinDistance2(const Vec3& x, const LightNode& n) {
  float d2 = 0;
  for (int i = 0; i < 3; ++i) {
    float v = std::max(std::max(n.lo[i] - x[i], x[i] - n.hi[i]), 0.f);
    d2 += v * v;
  }
  return d2;
}

float MaxDirectionality(const LightNode& n, const Cone& toward_x) {
  float d = n.d_omni;
  if (n.cone_half >= 0 && (n.d_cos > 0 || n.d_hemi > 0)) {
    float gap = AngleBetween(n.cone_axis, toward_x.axis) - n.cone_half - toward_x.half;
    if (gap < 0.5f * kPi) {
      d += n.d_cos * (gap <= 0 ? 1.f : std::cos(gap)) + n.d_hemi;
    }
  }
  return d;
}

}  // namespace bdlc
