#include "renderer/integrators/vpl_lightcuts.h"

#include <algorithm>

#include "renderer/core/rng.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/vpl/equiangular_technique.h"
#include "renderer/vpl/eye_path.h"

namespace bdlc {

VplLightcuts::VplLightcuts(const Scene& scene, const VplSet& vpls, const LightTree& tree,
                           VplLightcutSettings settings)
    : scene_(scene),
      vpls_(vpls),
      tree_(tree),
      s_(settings),
      point_lights_(PointLightVpls(vpls)),
      subsurface_(scene) {}

Color VplLightcuts::RenderPixel(int x, int y, RenderCounters* counters) const {
  const Camera& cam = scene_.camera();
  const VplRenderSettings& r = s_.render;
  uint64_t pixel = uint64_t(y) * cam.width() + x;
  float inv_e = 1.f / float(r.eye_paths);
  const SubsurfaceTransitBound* subsurface = subsurface_.empty() ? nullptr : &subsurface_;
  LightcutSettings lc{s_.error, s_.max_cut, r.weights, 0, s_.floor, s_.infinite_leaf_chord2, 0, subsurface};
  LightcutStats st;
  std::vector<Vps> vps;
  std::vector<uint32_t> eye;
  uint64_t made = 0;
  Color L;
  for (int e = 0; e < r.eye_paths; ++e) {
    Sampler sampler(r.seed, kCameraDomain, pixel, uint64_t(e));
    Ray ray = CameraRay(scene_, x, y, sampler);
    ++counters->camera_samples;
    lc.representative_set = uint32_t(e % s_.representatives);
    lc.narrow_set = NarrowSet(HashCombine(r.seed, pixel), uint32_t(e));
    Color Le = TraceEyePath(scene_, ray, Color(inv_e), r.eye(), sampler, counters,
                            [&](const Vps& v) {
                              ++made;
                              if (s_.multidimensional) {
                                vps.push_back(v);
                                eye.push_back(uint32_t(e));
                                return Color();
                              }
                              uint64_t before = st.cut_size;
                              Color c = SolveLightcut(scene_, vpls_, tree_, v, lc, &st);
                              RecordCut(st.cut_size - before, counters);
                              return c;
                            });
    if (r.eye().equiangular) {
      Sampler eq(r.seed, kEquiangularDomain, pixel, uint64_t(e));
      Le += EquiangularTechnique(scene_, vpls_, point_lights_, ray, scene_.camera_medium(), Color(inv_e),
                                 r.weights, eq, counters);
    }
    if (!Le.IsFinite()) ++counters->nonfinite_samples;
    L += Le;
  }
  if (s_.multidimensional && !vps.empty()) {
    GatherTree gather(vps, HashCombine(r.seed, pixel));
    MultidimSettings md{s_.error, s_.max_cut, r.weights, s_.floor, s_.representatives,
                        s_.infinite_leaf_chord2, HashCombine(r.seed, pixel), subsurface};
    uint64_t before = st.cut_size;
    Color c = SolveMultidimensional(scene_, vpls_, tree_, vps, eye, gather, md, &st);
    RecordCut(st.cut_size - before, counters);
    if (!c.IsFinite()) ++counters->nonfinite_samples;
    L += c;
  }
  counters->shadow_rays += st.shadow_rays;
  counters->medium_inconsistencies += st.medium_inconsistencies;
  counters->pairs += st.pairs;
  counters->sensor_points += made;
  return L;
}

void VplLightcuts::RecordCut(uint64_t size, RenderCounters* counters) const {
  counters->cut_total += size;
  ++counters->cuts;
  if (size >= uint64_t(s_.max_cut)) ++counters->cuts_at_max;
  counters->cut_max = std::max(counters->cut_max, size);
}

}  // namespace bdlc
