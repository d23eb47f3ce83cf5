// The lightcut methods as tests run them: their settings from a frame, the
// three methods by name, a whole-image render, and the VPL record the light
// pass would store at an eye vertex (for tests that close real eye paths
// through each technique's own code).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/frame/vpl_frame.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/materials/bsdf.h"
#include "renderer/render/render_image.h"
#include "renderer/vpl/eye_path.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc::test {

inline VplRenderSettings CutSettings(const VplFrame& f, int eye_paths, bool bidirectional, bool kk = false) {
  return {.eye_paths = eye_paths,
          .seed = 1,
          .max_depth = -1,
          .weights = {.c_clamp = f.c_clamp, .c_d = 1, .kollig_keller = kk},
          .bidirectional = bidirectional};
}

// The three lightcut methods, for tests that hold each to one expectation.
struct CutMethod {
  const char* name;
  bool bidirectional, kk;
};
inline constexpr CutMethod kCutMethods[] = {{"vpl", false, false}, {"bdlc", true, false}, {"bdlc-kk", true, true}};

inline Image RenderCuts(const Scene& scene, const VplFrame& f, const VplRenderSettings& r,
                        float error = 0.02f, int threads = 0, ImageRenderStats* stats = nullptr,
                        float infinite_leaf_chord2 = 0) {
  VplLightcutSettings s{.render = r, .error = error, .max_cut = 20000};
  s.floor = 0.01f * f.adaptation;
  s.infinite_leaf_chord2 = infinite_leaf_chord2;
  VplLightcuts lc(scene, f.vpls, f.tree, s);
  return RenderImage(lc, scene.camera().width(), scene.camera().height(), 8, threads, stats);
}

// The VPL at eye vertex `x` lit from `toward` (the next vertex of the path,
// nearer the light): what the VPL pass would store there, on a surface or
// in a medium; where the eye path left a subsurface material, light enters
// (an entry VPL), and where it entered one, light leaves by the exit's BSDF.
inline Vpl VplAtEyeVertex(const Vps& x, const Vec3& toward) {
  // As EvaluatePair's ψ: the VPS there rounds the same vector to PackedUnit.
  Vec3 d = toward - x.hit.p, wi = d / std::sqrt(LengthSquared(d));
  if (x.InMedium()) return MediumVpl(x.hit.p, wi, x.medium, x.phase, Color(1.f));
  const SurfaceHit& h = x.hit;
  Vpl v;
  if (x.subsurface_exit) {
    v.kind = VplKind::kSubsurfaceEntry;
    v.p = h.p;
    v.n = h.frame.n;
    v.ng = h.ng;
    v.index = h.shape;
    v.I = Color(1.f);
    return v;
  }
  const Bsdf* bsdf = h.bsdf;
  if (const SubsurfaceMaterial* m = AsSubsurface(bsdf)) {
    bsdf = &m->exit();
    wi = h.frame.n;
  }
  v.kind = VplKind::kSurface;
  v.p = h.p;
  v.n = h.frame.n;
  v.ng = h.ng;
  v.s = h.frame.s;
  v.wi = wi;
  v.uv = h.uv;
  v.uv_width = h.uv_width;
  v.index = h.shape;
  v.alpha_d = DirectionalityNorm(*bsdf, h.frame.ToLocal(wi), {h.uv, h.uv_width});  // unrounded, as the pass
  v.I = Color(1.f);
  return v;
}

// The VPLs a frame holds on area emitters (to close eye paths with).
inline std::vector<const Vpl*> EmitterVpls(const VplFrame& f) {
  std::vector<const Vpl*> out;
  for (const Vpl& v : f.vpls.vpls)
    if (v.kind == VplKind::kCosine) out.push_back(&v);
  return out;
}

// The VPSs of eye path `e` (seeded by it) through pixel (e mod res, e / res mod res).
inline std::vector<Vps> EyeChain(const Scene& scene, uint64_t e, int res, const EyePathSettings& eye) {
  Sampler sampler(3, kCameraDomain, e, 0);
  Ray ray = CameraRay(scene, int(e % res), int(e / res % res), sampler);
  std::vector<Vps> chain;
  RenderCounters counters;
  TraceEyePath(scene, ray, Color(1.f), eye, sampler, &counters, [&](const Vps& v) {
    chain.push_back(v);
    return Color();
  });
  EXPECT_EQ(counters.medium_inconsistencies, 0u);
  return chain;
}

// An eye path `chain` closed by `light`: technique j is the VPS chain[j]
// with the VPL the light pass would store at chain[j + 1] (the last one
// with `light`); each technique's weights, and the one-loop reference over
// the whole path with T τ_w as the pairs take it. `valid` is false when
// some pair carries nothing.
struct ClosedPath {
  bool valid = false;
  std::vector<PairTerms> terms;
  std::vector<PairWeights> w;
  std::vector<double> ref;
};

inline ClosedPath WeighClosedPath(const Scene& scene, const std::vector<Vps>& chain, const Vpl& light,
                                  const WeightSettings& ws) {
  ClosedPath c;
  size_t n = chain.size();
  c.terms.resize(n);
  c.w.resize(n);
  for (size_t j = 0; j < n; ++j) {
    Vpl vpl = j + 1 < n ? VplAtEyeVertex(chain[j + 1], j + 2 < n ? chain[j + 2].hit.p : light.p) : light;
    c.terms[j] = EvaluatePair(scene, chain[j], vpl);
    if (!c.terms[j].valid) return c;
    c.w[j] = PairTechniqueWeights(scene, chain[j], vpl, c.terms[j], ws);
  }
  std::vector<double> m, d, t;
  std::vector<bool> delta(n + 1, false);
  d.push_back(0);  // D_1 enters no weight: Γ_1 = ∞, and there is no w_0
  for (size_t j = 0; j < n; ++j) {
    m.push_back(WeightScalar(c.terms[j].M));
    d.push_back(WeightScalar(c.terms[j].D));
    t.push_back(c.terms[j].T * c.terms[j].tau_w);  // in float, as the pairs take it
  }
  m.push_back(0);
  c.ref = PathWeights(m, d, delta, t, RoleOf(scene, light), ws);
  c.valid = true;
  return c;
}

// Each technique's w_j equals the reference's and what technique j + 1
// recomputes as its w_{j−1}, to rounding; returns Σ w (checked ≤ 1).
// Counts the later techniques that take weight, and the worst mismatch.
inline double ExpectTechniquesAgree(const ClosedPath& c, uint64_t path, int* later_weight,
                                    double* worst_mismatch) {
  double sum = 0;
  size_t n = c.w.size();
  for (size_t j = 0; j < n; ++j) {
    const std::vector<PairWeights>& w = c.w;
    sum += w[j].w;
    double scale = std::max(c.ref[j], 1e-3);
    *worst_mismatch = std::max(*worst_mismatch, std::abs(w[j].w - c.ref[j]) / scale);
    EXPECT_NEAR(w[j].w, c.ref[j], 1e-9 * scale) << "path " << path << ", technique " << j + 1 << " of " << n;
    if (j > 0) {
      EXPECT_NEAR(w[j].w_prev, w[j - 1].w, 1e-9 * std::max(w[j - 1].w, 1e-3))
          << "path " << path << ": technique " << j + 1 << " recomputes w_" << j << " otherwise";
      *later_weight += w[j].w > 1e-3;
    }
  }
  EXPECT_LE(sum, 1 + 1e-12) << "path " << path;
  return sum;
}

}  // namespace bdlc::test
