// Microfacet distributions (Beckmann, GGX) with Smith shadowing, anisotropic
// roughness (alpha_u along the frame's s axis, alpha_v along t).
//
// GGX normals are drawn from the distribution of visible normals (Heitz
// 2018); Beckmann normals from D(m) cos θm (Walter et al. 2007). Pdf()
// matches whichever Sample() uses.
#pragma once

#include "renderer/core/frame.h"
#include "renderer/core/math.h"
#include "renderer/core/vec.h"
#include "renderer/materials/cone_bound.h"

namespace bdlc {

enum class MicrofacetType { kBeckmann, kGGX };

class Microfacet {
 public:
  Microfacet(MicrofacetType type, float alpha_u, float alpha_v);

  MicrofacetType type() const { return type_; }
  float alpha_u() const { return au_; }
  float alpha_v() const { return av_; }

  // Normal distribution D(m), per unit solid angle of m, with ∫ D(m) cos θm = 1.
  float D(const Vec3& m) const;
  // Smith masking for direction w with microfacet normal m.
  float G1(const Vec3& w, const Vec3& m) const;
  float G(const Vec3& wo, const Vec3& wi, const Vec3& m) const { return G1(wo, m) * G1(wi, m); }

  // Samples a microfacet normal as seen from wo (wo.z > 0 side; callers
  // mirror wo into the upper hemisphere first).
  Vec3 Sample(const Vec3& wo, Vec2 u) const;
  // Density of Sample() producing m, per unit solid angle of m.
  float Pdf(const Vec3& wo, const Vec3& m) const;

 private:
  float Lambda(const Vec3& w) const;

  MicrofacetType type_;
  float au_, av_;
};

}  // namespace bdlc

namespace bdlc {

// Upper bound of D(m) over the microfacet normals m of a cone (shading
// frame), from the smallest angle θ between the cone and the normal: D
// decreases with θ for GGX (any α) and for Beckmann with α ≤ 1/√2; beyond,
// the Beckmann bound uses the maximum of its θ profile.
float MaxDOverCone(const Microfacet& mf, const Cone& normals);

// D(m) ≤ scale · LobeFalloff(shape, rate, tan²θm) for every m: Gaussian for
// Beckmann, rational for GGX.
struct DistributionBound {
  float scale, rate;
  LobeShape shape;
};
DistributionBound BoundOfD(const Microfacet& mf);

}  // namespace bdlc
