#include "renderer/media/sggx_phase.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/math.h"

namespace bdlc {
namespace {

// ωᵀ S ω for S as (xx, yy, zz, xy, xz, yz).
float Quadratic(const float* s, const Vec3& a, const Vec3& b) {
  return a.x * (s[0] * b.x + s[3] * b.y + s[4] * b.z) + a.y * (s[3] * b.x + s[1] * b.y + s[5] * b.z) +
         a.z * (s[4] * b.x + s[5] * b.y + s[2] * b.z);
}

double Determinant(const float* s) {
  double xx = s[0], yy = s[1], zz = s[2], xy = s[3], xz = s[4], yz = s[5];
  return xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
}

}  // namespace

float SggxPhase::ProjectedArea(const float* s, const Vec3& w) {
  return std::sqrt(std::max(0.f, Quadratic(s, w, w)));
}

float SggxPhase::D(const float* s, const Vec3& m) {
  double det = Determinant(s);
  if (!(det > 0)) return 0;
  // mᵀS⁻¹m through the adjugate: S⁻¹ = adj(S)/|S|.
  double xx = s[0], yy = s[1], zz = s[2], xy = s[3], xz = s[4], yz = s[5];
  double a00 = yy * zz - yz * yz, a11 = xx * zz - xz * xz, a22 = xx * yy - xy * xy;
  double a01 = xz * yz - xy * zz, a02 = xy * yz - xz * yy, a12 = xy * xz - xx * yz;
  double q = (m.x * (a00 * m.x + a01 * m.y + a02 * m.z) + m.y * (a01 * m.x + a11 * m.y + a12 * m.z) +
              m.z * (a02 * m.x + a12 * m.y + a22 * m.z)) /
             det;
  return float(1 / (M_PI * std::sqrt(det) * q * q));
}

float SggxPhase::MaxEigenvalueBound(const float* s) {
  float trace = s[0] + s[1] + s[2];
  float rows = std::max({s[0] + std::abs(s[3]) + std::abs(s[4]), s[1] + std::abs(s[3]) + std::abs(s[5]),
                         s[2] + std::abs(s[4]) + std::abs(s[5])});
  return std::min(trace, rows);
}

void SggxPhase::Fiber(const Vec3& t, float r, float* s) {
  // r² t tᵀ + (I − t tᵀ) = I + (r² − 1) t tᵀ.
  float k = r * r - 1;
  s[0] = 1 + k * t.x * t.x, s[1] = 1 + k * t.y * t.y, s[2] = 1 + k * t.z * t.z;
  s[3] = k * t.x * t.y, s[4] = k * t.x * t.z, s[5] = k * t.y * t.z;
}

void SggxPhase::Surface(const Vec3& n, float r, float* s) {
  // n nᵀ + r² (I − n nᵀ) = r² I + (1 − r²) n nᵀ.
  float k = 1 - r * r, r2 = r * r;
  s[0] = r2 + k * n.x * n.x, s[1] = r2 + k * n.y * n.y, s[2] = r2 + k * n.z * n.z;
  s[3] = k * n.x * n.y, s[4] = k * n.x * n.z, s[5] = k * n.y * n.z;
}

float SggxPhase::Eval(const Vec3& wo, const Vec3& wi, const PhaseContext& ctx) const {
  Vec3 h = wo + wi;
  float len = Length(h), area = ProjectedArea(ctx.sggx, wo);
  if (!(len > 0) || !(area > 0)) return 0;
  return D(ctx.sggx, h / len) / (4 * area);
}

std::optional<PhaseSample> SggxPhase::Sample(const Vec3& wo, Vec2 u, const PhaseContext& ctx) const {
  // Visible normals (Heitz et al. 2015, §4.2) in the frame (e_k, e_j, e_i = wo).
  const float* s = ctx.sggx;
  Frame f = Frame::FromNormal(wo);
  const Vec3 ek = f.s, ej = f.t, ei = wo;
  float sjj = Quadratic(s, ej, ej), sii = Quadratic(s, ei, ei);
  float skj = Quadratic(s, ek, ej), ski = Quadratic(s, ek, ei), sji = Quadratic(s, ej, ei);
  float det = float(Determinant(s));
  float tmp = std::sqrt(std::max(0.f, sjj * sii - sji * sji));
  if (!(tmp > 0) || !(sii > 0) || !(det > 0)) return std::nullopt;
  float inv_sii = 1 / std::sqrt(sii);
  Vec3 mk(std::sqrt(det) / tmp, 0, 0);
  Vec3 mj(-(ski * sji - skj * sii) / tmp * inv_sii, tmp * inv_sii, 0);
  Vec3 mi = Vec3(ski, sji, sii) * inv_sii;
  float r = std::sqrt(u.x), phi = 2 * kPi * u.y;
  float a = r * std::cos(phi), b = r * std::sin(phi), c = SafeSqrt(1 - a * a - b * b);
  Vec3 m_local = Normalize(mk * a + mj * b + mi * c);
  Vec3 m = Normalize(ek * m_local.x + ej * m_local.y + ei * m_local.z);
  Vec3 wi = Normalize(m * (2 * Dot(wo, m)) - wo);
  float pdf = Eval(wo, wi, ctx);
  if (!(pdf > 0) || !std::isfinite(pdf)) return std::nullopt;
  return PhaseSample{wi, pdf, 1.f};
}

float SggxPhase::MaxEval() const { return kInfinity; }

float SggxPhase::MaxEvalOverCone(const Vec3& fixed, const Cone&, const PhaseContext& ctx) const {
  float area = ProjectedArea(ctx.sggx, fixed), det = float(Determinant(ctx.sggx));
  if (!(area > 0) || !(det > 0)) return 0;
  float l = MaxEigenvalueBound(ctx.sggx);
  return l * l / (kPi * std::sqrt(det)) / (4 * area) * (1 + 1e-4f);
}

}  // namespace bdlc
