// The vpl method end to end: energy against the path tracer, determinism,
// and finite values in the hard cases of VPL rendering.
#include <gtest/gtest.h>

#include "renderer/image/metrics.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/materials/ward.h"
#include "renderer/render/render_image.h"
#include "renderer/frame/vpl_frame.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

Image RenderVpl(const Scene& scene, const VplFrame& f, int eye_paths, int threads,
                bool multidimensional = true) {
  VplLightcutSettings s;
  s.multidimensional = multidimensional;
  s.render = {.eye_paths = eye_paths, .seed = 1, .max_depth = -1, .weights = {.c_clamp = f.c_clamp, .c_d = 1}};
  s.floor = 0.01f * f.adaptation;
  VplLightcuts lc(scene, f.vpls, f.tree, s);
  return RenderImage(lc, scene.camera().width(), scene.camera().height(), 8, threads, nullptr);
}

TEST(VplMethod, NeverExceedsThePathTracedEnergyAndLosesLittle) {
  auto scene = test::GlossyBox(24);
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = 2});
  Image vpl = RenderVpl(*scene, f, 4, 0);
  Image pt = test::RenderPt(*scene, {.spp = 1024, .max_depth = -1, .rr_depth = 5, .seed = 2});
  ASSERT_EQ(CountNonFinite(vpl), 0u);
  ImageMetrics m = CompareImages(vpl, pt);
  RecordProperty("energy_ratio", std::to_string(m.energy_ratio));
  // Clamping only removes energy. Measured: 0.892 with C_clamp = L_a/(800
  // I_avg) (0.889 with the plain log-average L_a); 0.960 with clamping off
  // (the diffuse-VPL cap C_D = 1 on the glossy sphere); 0.978 with no
  // weight at all, the rest being the noise of the sphere's highlight,
  // which point lights render as sparse lobes.
  EXPECT_LT(m.energy_ratio, 1.02);
  EXPECT_GT(m.energy_ratio, 0.87) << "clamping and C_D lose about a tenth here (0.89), not more";
}

TEST(VplMethod, SameImageForOneAndTwoThreads) {
  auto scene = test::GlossyBox(16);
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 5000, .seed = 3});
  for (bool md : {true, false}) {
    Image a = RenderVpl(*scene, f, 4, 1, md), b = RenderVpl(*scene, f, 4, 2, md);
    for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << md;
  }
}

TEST(VplMethod, HardPairsStayFinite) {
  auto scene = test::GlossyBox(8);
  // A VPS on the floor (-y face of the cube at y = -1) looking up.
  Ray down{Vec3(0.1f, 0, 0), Vec3(0, -1, 0)};
  std::optional<SurfaceHit> hit = scene->Intersect(down);
  ASSERT_TRUE(hit);
  auto ward = std::make_shared<Ward>(MakeConstant(Color(0.05f)), MakeConstant(Color(0.5f)), 0.005f,
                                     0.005f, WardVariant::kWard);
  SurfaceHit glossy = *hit;
  glossy.bsdf = ward.get();
  for (const SurfaceHit& h : {*hit, glossy}) {
    for (Vec3 wo_world : {Vec3(0, 1, 0), Normalize(Vec3(1, 1e-6f, 0)), Normalize(Vec3(0.3f, 1, 0))}) {
      Vec3 wo = h.frame.ToLocal(wo_world);
      if (wo.z <= 0) continue;
      for (bool later : {false, true}) {
      Vps vps{h, wo, Color(0.25f), 0.5f};
      vps.wo_world = wo_world;
      if (later)  // a bdlc VPS after a near-singular segment and a spread subpath
        vps.weights = {.first = false, .gamma_prev = kInfinity, .gamma = 1, .p_prev = 0.5,
                       .sum_before_prev = 0.2, .m_prev = 1e3, .t_prev = 1e30, .theta = 1};
      // VPLs: at the VPS itself, 1e-20 away, at grazing, at the mirror
      // direction of the sharp lobe, and two coincident ones.
      std::vector<Vpl> vpls;
      Vpl v;
      v.kind = VplKind::kSurface;
      v.n = v.ng = Vec3(0, 1, 0);
      v.s = Vec3(1, 0, 0);
      v.wi = Vec3(0, 1, 0);
      v.I = Color(1.f);
      v.index = h.shape;
      v.alpha_d = 0.5f;
      for (Vec3 p : {h.p, h.p + Vec3(1e-20f, 0, 0), h.p + Vec3(1, 1e-5f, 0),
                     h.p + Reflect(wo_world, Vec3(0, 1, 0)) * 0.5f}) {
        v.p = p;
        vpls.push_back(v);
        vpls.push_back(v);
      }
      VplSet set;
      set.vpls = vpls;
      LightTree tree(set.vpls);
      for (float clamp : {kInfinity, 1e-3f}) {
        LightcutStats st;
        for (const Vpl& vpl : vpls) {
          Color c = PairValue(*scene, vps, vpl, {.c_clamp = clamp}, &st);
          EXPECT_TRUE(c.IsFinite() && c.r >= 0) << fmt::format("{}", c);
        }
        for (uint32_t n = 0; n < tree.nodes().size(); ++n) {
          float b = NodeErrorBound(vps, tree, n, {.weights = {.c_clamp = clamp}});
          EXPECT_FALSE(std::isnan(b));
          EXPECT_GE(b, 0);
        }
        Color L = SolveLightcut(*scene, set, tree, vps, {.weights = {.c_clamp = clamp}}, &st);
        EXPECT_TRUE(L.IsFinite()) << fmt::format("{}", L);
      }
      }
    }
  }
}

}  // namespace
}  // namespace bdlc
