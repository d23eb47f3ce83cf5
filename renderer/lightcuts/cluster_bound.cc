#include "renderer/lightcuts/cluster_bound.h"

#include <algorithm>
#include <cmath>

#include "renderer/subsurface/subsurface_material.h"

namespace bdlc {

Cone DirectionConeToCluster(const Vec3& x, const LightNode& n) {
  Vec3 center = n.lo * 0.5f + n.hi * 0.5f;
  float radius = 0.5f * Length(n.hi - n.lo);
  if (n.infinite) {
    // Unit directions inside a box of centre c and half-diagonal r: within
    // asin(r / |c|) of c when |c| > r.
    float len = Length(center);
    if (!(len > radius)) return Cone::Sphere();
    return Cone::FromSine(center / len, radius / len * 1.0001f + 1e-6f);
  }
  Vec3 d = center - x;
  float dist = Length(d);
  if (!(dist > radius)) return Cone::Sphere();
  return Cone::FromSine(d / dist, radius / dist * 1.0001f + 1e-6f);  // widened for rounding
}

float MinDistance2(const Vec3& x, const LightNode& n) {
  float d2 = 0;
  for (int i = 0; i < 3; ++i) {
    float v = std::max(std::max(n.lo[i] - x[i], x[i] - n.hi[i]), 0.f);
    d2 += v * v;
  }
  return d2;
}

float MaxDirectionality(const LightNode& n, const CubeMapBound* map, const Cone& toward_x) {
  float d = n.d_omni + (map ? map->MaxOver(toward_x) : 0.f);
  if (n.oriented && (n.d_cos > 0 || n.d_hemi > 0)) {
    // The largest cos between a member's normal and a direction toward x.
    float cos_gap = MaxCosTo(n.cone.Widened(toward_x), toward_x.axis);
    if (cos_gap > 0) d += n.d_cos * cos_gap + n.d_hemi;
  }
  return d;
}

SubsurfaceTransitBound::SubsurfaceTransitBound(const Scene& scene) {
  std::vector<const SubsurfaceMaterial*> seen;
  for (const Shape& shape : scene.shapes()) {
    const SubsurfaceMaterial* m = AsSubsurface(shape.bsdf.get());
    if (!m || std::find(seen.begin(), seen.end(), m) != seen.end()) continue;
    seen.push_back(m);
    profiles_.push_back(m->profile());
  }
}

float SubsurfaceTransitBound::Max(float d_min) const {
  float t = 0;
  for (const DiffusionProfile& p : profiles_) t = std::max(t, p.Eval(d_min).Max());
  return t * kPi * 1.0001f;
}

}  // namespace bdlc
