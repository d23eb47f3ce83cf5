#include "renderer/vpl/vpl_acceptance.h"

#include <algorithm>
#include <cmath>

namespace bdlc {

namespace {
constexpr int kMaxDeltaBounces = 8;  // through mirrors and glass to the first non-delta hit
}  // namespace

VplAcceptance::VplAcceptance(const Scene& scene, uint64_t seed, const VplAcceptanceSettings& s)
    : scene_(scene), s_(s) {
  const Camera& camera = scene.camera();
  Bounds3 b = scene.bounds();
  float radius = b.Empty() ? 1.f : 0.5f * Length(b.Diagonal());
  float d_min = std::max(1e-2f * radius, 1e-12f);
  max_inv_d2_ = 1 / (d_min * d_min);
  // Pixels spread over the image: stratified in a √n × √n grid.
  int side = std::max(1, int(std::ceil(std::sqrt(double(s.sensors)))));
  for (int k = 0; k < side * side && int(sensors_.size()) < s.sensors; ++k) {
    Sampler sampler(seed, kVplAcceptanceDomain, ~uint64_t(0), uint64_t(k));
    Vec2 cell((k % side + sampler.Next1D()) / side, (k / side + sampler.Next1D()) / side);
    Ray ray = camera.GenerateRay(Vec2(cell.x * camera.width(), cell.y * camera.height()), sampler.Next2D());
    for (int bounce = 0; bounce <= kMaxDeltaBounces; ++bounce) {
      std::optional<SurfaceHit> hit = scene.Intersect(ray);
      if (!hit) break;
      Vec3 wo_world = -Normalize(ray.d);
      hit->FaceFrameTo(wo_world);
      Vec3 wo = hit->frame.ToLocal(wo_world);
      if (Dot(wo_world, hit->ng) * wo.z <= 0) break;
      BsdfContext ctx{hit->uv, Transport::kRadiance, hit->uv_width};
      const Bsdf* bsdf = hit->bsdf;
      if (bsdf->HasNonDelta()) {
        float alpha = bsdf->Albedo(wo, ctx).Max();
        if (alpha > 0) sensors_.push_back(Vps{*hit, wo, Color(1.f), alpha, {}, wo_world});
        break;
      }
      std::optional<BsdfSample> bs = bsdf->Sample(wo, sampler.Next1D(), sampler.Next2D(), ctx);
      if (!bs) break;
      Vec3 wi_world = hit->frame.ToWorld(bs->wi);
      if (Dot(wi_world, hit->ng) * bs->wi.z <= 0) break;
      ray = hit->SpawnRay(wi_world);
    }
  }
}

double VplAcceptance::Contribution(const Vpl& v, Sampler& sampler) const {
  if (sensors_.empty()) return 0;
  double sum = 0;
  for (int t = 0; t < s_.tests; ++t) {
    const Vps& x = sensors_[std::min(sensors_.size() - 1, size_t(sampler.Next1D() * sensors_.size()))];
    PairTerms p = EvaluatePair(scene_, x, v);
    if (!p.valid) continue;
    double c = (x.S * p.M * p.D * v.I).Luminance() * std::min(p.T, max_inv_d2_);
    if (c > 0 && !scene_.Occluded(p.shadow)) sum += c;
  }
  return sum / s_.tests;
}

float VplAcceptance::Probability(double phi) const {
  if (!(mean_ > 0)) return 1;
  return float(std::clamp(phi / mean_, double(s_.p_min), 1.0));
}

}  // namespace bdlc
