// The lightcut methods as tests run them: their settings from a frame, the
// three methods by name, a whole-image render, and the VPL record the light
// pass would store at an eye vertex (for tests that close real eye paths
// through each technique's own code).
#pragma once

#include <cmath>

#include "renderer/frame/vpl_frame.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/materials/bsdf.h"
#include "renderer/render/render_image.h"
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
// in a medium.
inline Vpl VplAtEyeVertex(const Vps& x, const Vec3& toward) {
  // As EvaluatePair's ψ: the VPS there rounds the same vector to PackedUnit.
  Vec3 d = toward - x.hit.p, wi = d / std::sqrt(LengthSquared(d));
  if (x.InMedium()) return MediumVpl(x.hit.p, wi, x.medium, x.phase, Color(1.f));
  const SurfaceHit& h = x.hit;
  Vpl v;
  v.kind = VplKind::kSurface;
  v.p = h.p;
  v.n = h.frame.n;
  v.ng = h.ng;
  v.s = h.frame.s;
  v.wi = wi;
  v.uv = h.uv;
  v.uv_width = h.uv_width;
  v.index = h.shape;
  v.alpha_d = DirectionalityNorm(*h.bsdf, h.frame.ToLocal(wi), {h.uv, h.uv_width});  // unrounded, as the pass
  v.I = Color(1.f);
  return v;
}

}  // namespace bdlc::test
