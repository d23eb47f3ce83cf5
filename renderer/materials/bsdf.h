// The BSDF interface.
//
// Contract, once for every material:
// - Directions live in the local shading frame (z = shading normal) and both
//   point away from the surface: `wo` toward the viewer/previous vertex (for
//   radiance transport), `wi` toward the light/next vertex.
// - Eval(wo, wi) returns f(wo, wi) * |cos θi|, the non-delta part only. It is
//   zero for directions a lobe cannot reach and never NaN or Inf, including
//   grazing (z = 0) and below-horizon directions.
// - Pdf(wo, wi) is the solid-angle density with which Sample() produces wi
//   through its non-delta lobes (lobe selection probability included).
// - Sample() returns wi, weight = f * |cos θi| / pdf, and pdf. A sample from a
//   delta lobe has `delta` set, pdf = the probability of choosing that lobe
//   and weight = the lobe's reflectance / that probability. nullopt means the
//   sample carries no energy (absorbed or below the horizon).
// - `mode` says which quantity is transported: radiance scales refracted
//   light by 1/η², importance does not (Veach 1997, §5.2).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include "renderer/core/frame.h"
#include "renderer/core/vec.h"
#include "renderer/materials/cone_bound.h"
#include "renderer/textures/texture.h"

namespace bdlc {

enum class Transport { kRadiance, kImportance };

enum BsdfLobe : uint32_t {
  kDiffuseReflection = 1u << 0,
  kGlossyReflection = 1u << 1,
  kDeltaReflection = 1u << 2,
  kGlossyTransmission = 1u << 3,
  kDeltaTransmission = 1u << 4,
  // A subsurface-scattering material's boundary (subsurface_material.h):
  // besides its own lobes, a path may enter the surface and leave it elsewhere.
  kSubsurface = 1u << 5,
  kDeltaLobes = kDeltaReflection | kDeltaTransmission,
  kNonDeltaLobes = kDiffuseReflection | kGlossyReflection | kGlossyTransmission,
};

struct BsdfContext {
  Vec2 uv;
  Transport mode = Transport::kRadiance;
  // The footprint textures filter over, in uv units (see TexCoord).
  float uv_width = 0;
  TexCoord tex() const { return {uv, uv_width}; }
};

struct BsdfSample {
  Vec3 wi;
  Color weight;
  float pdf = 0;
  bool delta = false;
  // Relative index of refraction η_i/η_o crossed, 1 for reflection.
  float eta = 1;
};

// Eval(wo, wi) ≤ cosine · max(0, wi.z · sign(wo.z)) + peak · LobeFalloff(shape, rate, tan²(δ/2))
// for every wi, δ the angle between wi and `axis` (local frame, unit).
// Decreasing in δ: a bound at a smaller angle than the true one still holds.
struct LobeBound {
  float cosine = 0;
  Vec3 axis{0, 0, 1};
  float peak = 0;  // 0: no glossy lobe
  float rate = 0;
  LobeShape shape = LobeShape::kGaussian;
};

class Bsdf {
 public:
  explicit Bsdf(uint32_t lobes) : lobes_(lobes) {}
  virtual ~Bsdf() = default;

  uint32_t lobes() const { return lobes_; }
  bool HasNonDelta() const { return (lobes_ & kNonDeltaLobes) != 0; }
  bool IsPurelyDelta() const { return !HasNonDelta(); }

  virtual Color Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const = 0;
  virtual float Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const = 0;
  // `u_lobe` chooses a lobe, `u` the direction.
  virtual std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                           const BsdfContext& ctx) const = 0;
  // Estimate of the directional albedo toward `wo` (for path-length control
  // and light-path intensities, and the α of M and D); need not be exact,
  // but 0 exactly where Eval is 0 for every wi (a reflecting surface seen
  // from behind), so that no VPL or VPS is made where nothing scatters.
  virtual Color Albedo(const Vec3& wo, const BsdfContext& ctx) const = 0;

  // Upper bound of max over channels of Eval(wo, wi) for every wi in the
  // cone (local frame). Conservative, never an
  // estimate; infinity when the BSDF cannot bound itself. Lightcuts' M and
  // D bounds are built from it.
  virtual float MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                                const BsdfContext& ctx) const {
    return kInfinity;
  }
  // A bound by a cosine lobe about the normal plus a glossy lobe about an
  // axis (the mirror direction), for every wi (see LobeBound); nullopt when
  // the BSDF has none (transmitting lobes). With it a
  // cluster of sensor points bounds its materials in O(1) by two cones —
  // its normals and its lobe axes — exactly for Lambertian surfaces.
  virtual std::optional<LobeBound> BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const {
    return std::nullopt;
  }

 protected:
  // The sample for a direction a non-delta lobe chose: pdf from Pdf(),
  // weight Eval()/pdf; nullopt when it carries nothing or is not finite.
  std::optional<BsdfSample> SampleFor(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx,
                                      float eta = 1) const {
    float pdf = Pdf(wo, wi, ctx);
    if (!(pdf > 0) || !std::isfinite(pdf)) return std::nullopt;
    Color weight = Eval(wo, wi, ctx) / pdf;
    if (!weight.IsFinite()) return std::nullopt;
    return BsdfSample{wi, weight, pdf, false, eta};
  }

 private:
  uint32_t lobes_;
};

// A BSDF made of delta lobes only: nothing to evaluate or to weigh by MIS.
class DeltaBsdf : public Bsdf {
 public:
  using Bsdf::Bsdf;
  Color Eval(const Vec3&, const Vec3&, const BsdfContext&) const final { return {}; }
  float Pdf(const Vec3&, const Vec3&, const BsdfContext&) const final { return 0; }
  float MaxEvalOverCone(const Vec3&, const Cone&, const BsdfContext&) const final {
    return 0;
  }
  std::optional<LobeBound> BoundingLobe(const Vec3&, const BsdfContext&) const final {
    return LobeBound{};
  }
};

}  // namespace bdlc
