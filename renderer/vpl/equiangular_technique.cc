#include "renderer/vpl/equiangular_technique.h"

#include "renderer/lights/delta_lights.h"
#include "renderer/media/homogeneous_medium.h"
#include "renderer/sampling/equiangular.h"

namespace bdlc {
namespace {

const HomogeneousMedium* Homogeneous(const Scene& scene, int medium) {
  return dynamic_cast<const HomogeneousMedium*>(scene.medium(medium));
}

bool IsPointLight(const Vpl& v) { return v.kind == VplKind::kIsotropic || v.kind == VplKind::kSpot; }

// p_ff / (p_ff + p_eq), 1 where neither samples t.
float FlightShare(double p_ff, double p_eq) {
  double sum = p_ff + p_eq;
  return sum > 0 ? float(p_ff / sum) : 1.f;
}

// The equiangular sampler of a light's VPL for the piece from `o` along
// `d` of `length`: over the part a spot's cone lights (its cutoff below
// 90°; the whole piece otherwise), none where the piece misses the cone.
// One function for both samplers' densities, so their weights sum to one.
std::optional<Equiangular> LitPiece(const Scene& scene, const Vpl& light, const Vec3& o, const Vec3& d,
                                    float length) {
  float t_a = 0, t_b = length;
  if (light.kind == VplKind::kSpot) {
    const auto* spot = dynamic_cast<const SpotLight*>(scene.lights()[light.index].get());
    if (spot && spot->cos_cutoff() > 1e-3f) {
      auto lit = RayInCone(o, d, length, light.p, spot->frame().n, spot->cos_cutoff());
      if (!lit) return std::nullopt;
      t_a = lit->first, t_b = lit->second;
    }
  }
  return Equiangular::Toward(o, d, t_a, t_b, light.p);
}

}  // namespace

bool EquiangularApplies(const Scene& scene, int medium) { return Homogeneous(scene, medium) != nullptr; }

float EquiangularFlightShare(const Scene& scene, const Vps& vps, const Vpl& vpl) {
  if (vps.segment_t < 0 || !IsPointLight(vpl)) return 1;
  auto eq = LitPiece(scene, vpl, vps.segment_origin, -vps.wo_world, vps.segment_length);
  if (!eq) return 1;
  return FlightShare(Homogeneous(scene, vps.medium)->FlightDensity(vps.segment_t), eq->Pdf(vps.segment_t));
}

std::vector<uint32_t> PointLightVpls(const VplSet& vpls) {
  std::vector<uint32_t> out;
  for (uint32_t i = 0; i < vpls.vpls.size(); ++i)
    if (IsPointLight(vpls.vpls[i])) out.push_back(i);
  return out;
}

Color EquiangularTechnique(const Scene& scene, const VplSet& vpls, const std::vector<uint32_t>& lights,
                           const Ray& ray, int medium, const Color& beta, const WeightSettings& weights,
                           Sampler& sampler, RenderCounters* counters) {
  const HomogeneousMedium* m = Homogeneous(scene, medium);
  if (lights.empty() || !m) return {};
  // The piece free flight samples (AdvanceThroughMedia's first): up to
  // the first surface, null boundaries included.
  ++counters->rays;
  std::optional<SurfaceHit> hit = scene.Intersect(ray);
  Vec3 d = Normalize(ray.d);
  float length = hit ? hit->t : kInfinity;
  Color sum;
  for (uint32_t i : lights) {
    const Vpl& light = vpls.vpls[i];
    float u = sampler.Next1D();
    auto eq = LitPiece(scene, light, ray.o, d, length);
    if (!eq) continue;
    float t = eq->Sample(u);
    double p_eq = eq->Pdf(t);
    if (!(p_eq > 0) || !(t < length)) continue;
    // Free flight's weight at t with the balance heuristic's density:
    // σ_s T(t) / (p_ff + p_eq), which is σ_s T / p_eq times p_eq's share.
    Vps v{};
    v.hit.p = ray.o + d * t;
    v.S = beta * m->sigma_s() * m->Transmittance(t) / float(double(m->FlightDensity(t)) + p_eq);
    v.alpha_m = 1;
    v.wo_world = -d;
    v.medium = medium;
    v.phase_fn = &m->phase();
    if (v.S.IsBlack() || !v.S.IsFinite()) continue;
    PairTerms terms = EvaluatePair(scene, v, light);
    if (!terms.valid) continue;
    float w = float(PairWeight(scene, v, light, terms, weights));
    if (!(w > 0)) continue;
    Color tr = PairTransmittance(scene, v, light, terms, counters);
    sum += v.S * terms.M * terms.D * terms.T * light.I * tr * w;
  }
  return sum;
}

}  // namespace bdlc
