// Lightcuts against the exhaustive sum, and the bounds it relies on.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include "renderer/core/rng.h"
#include "renderer/image/metrics.h"
#include "renderer/integrators/vpl_exhaustive.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/lightcuts/cluster_bound.h"
#include "renderer/lightcuts/multidim_solver.h"
#include "renderer/materials/conductor.h"
#include "renderer/materials/dielectric.h"
#include "renderer/subsurface/subsurface_material.h"
#include "renderer/textures/texture.h"
#include "renderer/render/render_image.h"
#include "renderer/frame/vpl_frame.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/vpl/eye_path.h"
#include "renderer/vpl/vpl_pass.h"
#include "renderer/scene/loader/scene_loader.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

struct Fixture {
  std::unique_ptr<Scene> scene;
  VplSet vpls;
  LightTree tree;
};

Fixture Builtin(int res, uint64_t n_vpls, float c_d) {
  Fixture f;
  f.scene = MakeBuiltinScene();
  CameraParams cp = f.scene->camera().params();
  cp.width = cp.height = res;
  f.scene->SetCamera(cp);
  f.scene->Finalize();
  f.vpls = TraceVpls(*f.scene, {.target_vpls = n_vpls, .seed = 11});
  // Cube maps from 4 glossy VPLs up, so that small trees have mapped clusters.
  f.tree = BuildLightTree(*f.scene, f.vpls, c_d, 4);
  return f;
}

// Random VPSs: first hits of random camera rays (on glossy surfaces only:
// those whose lobe bound has a glossy lobe), with `material` instead of the
// surface's when given.
std::vector<Vps> RandomVps(const Scene& scene, int n, bool glossy_only = false,
                           const Bsdf* material = nullptr) {
  std::vector<Vps> out;
  Sampler s(5, 6, 7, 8);
  while (int(out.size()) < n) {
    Vec2 u = s.Next2D();
    Ray r = scene.camera().GenerateRay(Vec2(u.x * scene.camera().width(), u.y * scene.camera().height()), {});
    auto hit = scene.Intersect(r);
    if (!hit || !hit->bsdf->HasNonDelta()) continue;
    Vec3 wo = hit->frame.ToLocal(-r.d);
    float alpha = hit->bsdf->Albedo(wo, {hit->uv, Transport::kRadiance, hit->uv_width}).Max();
    if (wo.z <= 0 || alpha <= 0) continue;
    if (glossy_only) {
      std::optional<LobeBound> b = hit->bsdf->BoundingLobe(wo, {hit->uv, Transport::kRadiance, hit->uv_width});
      if (b && b->peak == 0) continue;
    }
    if (material) hit->bsdf = material;
    out.push_back(Vps{*hit, wo, Color(1.f) * alpha, alpha});
  }
  return out;
}

// The VPSs of bidirectional eye paths through random pixels, each with its
// weight state (later VPSs fold P_{j−1} min(M, Γ) into their bounds).
std::vector<Vps> EyePathVps(const Scene& scene, int paths, const WeightSettings& ws, uint64_t seed) {
  std::vector<Vps> out;
  EyePathSettings eye{.max_depth = -1, .bidirectional = true, .weights = ws};
  for (int e = 0; e < paths; ++e) {
    Sampler sampler(seed, kCameraDomain, uint64_t(e), 0);
    int w = scene.camera().width(), h = scene.camera().height();
    Ray ray = CameraRay(scene, int(Mix64(seed + e) % w), int(Mix64(seed ^ e) % h), sampler);
    RenderCounters c;
    TraceEyePath(scene, ray, Color(1.f / 16), eye, sampler, &c, [&](const Vps& v) {
      out.push_back(v);
      return Color();
    });
  }
  return out;
}

// The VPLs below each node, by one bottom-up pass (children follow parents).
std::vector<std::vector<uint32_t>> Members(const LightTree& tree) {
  const auto& nodes = tree.nodes();
  std::vector<std::vector<uint32_t>> members(nodes.size());
  for (size_t i = nodes.size(); i-- > 0;) {
    if (nodes[i].leaf) {
      members[i] = {nodes[i].rep};
    } else {
      members[i] = members[LightTree::Left(uint32_t(i))];
      members[i].insert(members[i].end(), members[nodes[i].right].begin(),
                        members[nodes[i].right].end());
    }
  }
  return members;
}

// S Σ w M T τ D I of one VPS over VPLs, per channel, visibility taken as 1
// and τ as τ_w: the exact transmittance of gray homogeneous media, above
// every estimate through grids (τ_w = 1 there); 1 without media. (The
// clamp caps w M T τ_w D, so a sum with τ = 1 may exceed C_clamp.)
Color WeightedSum(const Scene& scene, const VplSet& set, const Vps& v,
                  const std::vector<uint32_t>& vpls, const WeightSettings& weights) {
  Color sum;
  for (uint32_t m : vpls) {
    PairTerms t = EvaluatePair(scene, v, set.vpls[m]);
    if (!t.valid) continue;
    Color mtd = t.M * t.D * t.T * t.tau_w;
    float w = float(PairWeight(scene, v, set.vpls[m], t, weights));
    sum += mtd * set.vpls[m].I * w * v.S;
  }
  return sum;
}

TEST(ClusterBounds, NodeBoundCoversEveryMembersWeightedContribution) {
  // For random VPSs and every node of a small tree: the node's bound is at
  // least S Σ w M T D I over its VPLs (visibility taken as 1).
  Fixture f = Builtin(64, 1500, 1);
  LightcutSettings s{.weights = {.c_clamp = 50.f, .c_d = 1}};
  std::vector<Vps> vpss = RandomVps(*f.scene, 40);
  const auto& nodes = f.tree.nodes();
  std::vector<std::vector<uint32_t>> members = Members(f.tree);
  int checked = 0, violations = 0;
  for (const Vps& v : vpss) {
    for (size_t i = 0; i < nodes.size(); i += 7) {
      if (nodes[i].leaf) continue;
      float bound = NodeErrorBound(v, f.tree, uint32_t(i), s);
      // Per channel: the error of any one channel is what the bound covers.
      double sum = WeightedSum(*f.scene, f.vpls, v, members[i], s.weights).Max();
      ++checked;
      if (sum > bound * 1.001 + 1e-9) {
        if (++violations < 5) ADD_FAILURE() << "node " << i << ": sum " << sum << " > bound " << bound;
      }
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_GT(checked, 1000);
  EXPECT_GT(f.tree.maps().size(), 10u);
}

TEST(ClusterBounds, NodeBoundCoversVplsOnTheBackOfTwoSidedSurfaces) {
  // A two-sided sheet lit from below: its VPLs face away from its winding
  // normal, and light the floor under it. A cluster bound whose normal cone
  // kept the winding normal would bound their light toward the floor by 0.
  auto scene = test::LoadXml(test::SceneXml(R"(
    <emitter type="point"><point name="position" x="0" y="0" z="-0.5"/>
      <rgb name="intensity" value="10"/></emitter>
    <shape type="rectangle"><bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="3"/><translate z="-2"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>)",
                                            16, 16, R"(<lookat origin="0,0,-1.5" target="0,0,-2" up="0,1,0"/>)", 120));
  VplSet vpls = TraceVpls(*scene, {.target_vpls = 400, .seed = 3, .max_depth = 3});
  LightTree tree = BuildLightTree(*scene, vpls, 1, 4);
  LightcutSettings s{.weights = {.c_clamp = kInfinity, .c_d = 1}};
  std::vector<Vps> vpss = RandomVps(*scene, 20);
  std::vector<std::vector<uint32_t>> members = Members(tree);
  int violations = 0, lit = 0;
  for (const Vps& v : vpss)
    for (size_t i = 0; i < tree.nodes().size(); ++i) {
      if (tree.nodes()[i].leaf) continue;
      double sum = WeightedSum(*scene, vpls, v, members[i], s.weights).Max();
      lit += sum > 0;
      if (sum > NodeErrorBound(v, tree, uint32_t(i), s) * 1.001 + 1e-9) ++violations;
    }
  EXPECT_GT(lit, 100);
  EXPECT_EQ(violations, 0);
}

TEST(ClusterBounds, BoundsHoldOnATexturedGlossyFloor) {
  // A rough-plastic floor whose diffuse and specular reflectances and
  // roughness are bitmaps of random texels (α from 0 to 0.3), seen from near
  // to far (footprints of a few to hundreds of texels): every VPL and VPS
  // bounds its material by the values at its own point and footprint,
  // which Eval then uses too.
  std::filesystem::path dir = test::TempDir("textured_floor");
  std::mt19937 rng(7);
  std::vector<uint8_t> texels(64 * 64 * 3);
  for (uint8_t& t : texels) t = uint8_t(rng() % 256);
  ASSERT_TRUE(stbi_write_png((dir / "t.png").string().c_str(), 64, 64, 3, texels.data(), 64 * 3));
  std::ofstream((dir / "floor.xml").string()) << test::SceneXml(R"(
    <shape type="rectangle"><transform name="to_world"><scale x="0.5" y="0.5"/><translate y="1.9"/></transform>
      <emitter type="area"><rgb name="radiance" value="20"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><scale value="4"/></transform>
      <bsdf type="roughplastic"><string name="distribution" value="ggx"/>
        <texture type="scale" name="alpha"><float name="scale" value="0.3"/>
          <texture type="bitmap"><string name="filename" value="t.png"/><string name="filter_type" value="trilinear"/>
            <transform name="to_uv"><scale value="5"/></transform></texture></texture>
        <texture type="bitmap" name="diffuse_reflectance"><string name="filename" value="t.png"/>
          <string name="filter_type" value="trilinear"/><transform name="to_uv"><scale value="8"/></transform></texture>
        <texture type="bitmap" name="specular_reflectance"><string name="filename" value="t.png"/>
          <string name="filter_type" value="trilinear"/><transform name="to_uv"><scale value="3"/></transform></texture></bsdf></shape>)",
      32, 32, R"(<lookat origin="0,0.6,3" target="0,0,-2" up="0,1,0"/>)", 70);
  auto scene = LoadScene((dir / "floor.xml").string());
  scene->Finalize();
  VplSet vpls = TraceVpls(*scene, {.target_vpls = 1500, .seed = 3, .max_depth = 3});
  LightTree tree = BuildLightTree(*scene, vpls, 1, 4);
  std::vector<std::vector<uint32_t>> members = Members(tree);
  std::vector<Vps> vpss = RandomVps(*scene, 48, true);
  float min_width = kInfinity, max_width = 0;
  for (const Vps& v : vpss) min_width = std::min(min_width, v.hit.uv_width), max_width = std::max(max_width, v.hit.uv_width);
  EXPECT_GT(max_width, 8 * min_width) << "footprints near and far";

  LightcutSettings ls{.weights = {.c_clamp = 50.f, .c_d = 1}};
  int violations = 0, lit = 0;
  for (const Vps& v : vpss)
    for (size_t i = 0; i < tree.nodes().size(); i += 3) {
      if (tree.nodes()[i].leaf) continue;
      double sum = WeightedSum(*scene, vpls, v, members[i], ls.weights).Max();
      lit += sum > 0;
      if (sum > NodeErrorBound(v, tree, uint32_t(i), ls) * 1.001 + 1e-9 && ++violations < 5)
        ADD_FAILURE() << "node " << i << ": sum " << sum;
    }
  EXPECT_GT(lit, 1000);
  MultidimSettings ms{.weights = ls.weights};
  for (Vps& v : vpss) v.S = Color(1.f / 16) * v.alpha_m;
  GatherTree gather(vpss, 1);
  int pairs = 0;
  for (uint32_t g = 0; g < gather.nodes().size(); ++g) {
    const GatherNode& G = gather.nodes()[g];
    for (size_t l = 0; l < tree.nodes().size(); l += 11) {
      if (G.leaf && tree.nodes()[l].leaf) continue;
      Color total;
      for (uint32_t k = G.first; k < G.first + G.count; ++k)
        total += WeightedSum(*scene, vpls, vpss[gather.order()[k]], members[l], ms.weights);
      ++pairs;
      if (total.Max() > PairErrorBound(vpss, gather, g, tree, uint32_t(l), ms) * 1.001 + 1e-9 && ++violations < 5)
        ADD_FAILURE() << "gather " << g << ", light " << l << ": sum " << total.Max();
    }
  }
  EXPECT_GT(pairs, 500);
  EXPECT_EQ(violations, 0);
  std::filesystem::remove_all(dir);
}

TEST(ClusterBounds, SubsurfaceBoundsCoverEveryPair) {
  // Two subsurface objects (a Burley sphere with a boundary, an exponential
  // box) on a diffuse floor under an area light: their entry VPLs form a
  // subtree of their own, bounded by T̂ = π g(d_min) with M ≤ 1/π. For VPSs
  // where camera rays enter either object and VPSs on the floor, every
  // node's and every (gather, light) pair's bound is at least the weighted
  // sum over its members, clamped or not.
  auto scene = test::LoadXml(test::SceneXml(R"(
    <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><scale value="3"/>
      <translate y="-0.5"/></transform><bsdf type="diffuse"/></shape>
    <shape type="sphere"><point name="center" x="-0.3" y="0" z="0"/><float name="radius" value="0.5"/>
      <bsdf type="subsurface"><rgb name="radius" value="0.1, 0.05, 0.02"/><float name="eta" value="1.4"/></bsdf></shape>
    <shape type="cube"><transform name="to_world"><scale value="0.3"/><translate x="0.6" y="-0.2"/></transform>
      <bsdf type="subsurface"><string name="profile" value="exponential"/><rgb name="radius" value="0.02"/>
        <rgb name="albedo" value="0.9, 0.5, 0.3"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><rotate x="1" angle="90"/>
      <translate y="1.5"/></transform><emitter type="area"><rgb name="radiance" value="20"/></emitter></shape>)",
                                            32, 32, R"(<lookat origin="0,1,3" target="0,-0.2,0" up="0,1,0"/>)", 50));
  VplSet vpls = TraceVpls(*scene, {.target_vpls = 3000, .seed = 9});
  LightTree tree = BuildLightTree(*scene, vpls, kInfinity, 4);
  ASSERT_NE(tree.subsurface_root(), LightTree::kNone);
  std::vector<std::vector<uint32_t>> members = Members(tree);
  // Camera rays' first hits: entries (their M normalised by max EndWeight) and floor points.
  std::vector<Vps> vpss;
  Sampler rng(5, 6, 7, 8);
  int entries = 0;
  while (vpss.size() < 60) {
    Vec2 u = rng.Next2D();
    Ray r = scene->camera().GenerateRay(Vec2(u.x * 32, u.y * 32), {});
    auto hit = scene->Intersect(r);
    if (!hit) continue;
    Vec3 wo = hit->frame.ToLocal(-r.d);
    if (wo.z <= 0) continue;
    BsdfContext ctx{hit->uv, Transport::kRadiance, hit->uv_width};
    float alpha = 0;
    if (const SubsurfaceMaterial* m = AsSubsurface(hit->bsdf)) alpha = m->EndWeight(wo.z, ctx).Max(), ++entries;
    else if (hit->bsdf->HasNonDelta()) alpha = hit->bsdf->Albedo(wo, ctx).Max();
    if (alpha > 0) vpss.push_back(Vps{*hit, wo, Color(1.f / 16) * alpha, alpha});
  }
  EXPECT_GT(entries, 8);
  SubsurfaceTransitBound transit(*scene);
  int violations = 0, lit = 0;
  for (double c_clamp : {50.0, double(kInfinity)}) {
    LightcutSettings ls{.weights = {.c_clamp = c_clamp, .c_d = kInfinity}, .subsurface = &transit};
    for (const Vps& v : vpss)
      for (size_t i = 0; i < tree.nodes().size(); ++i) {
        if (tree.nodes()[i].leaf) continue;
        double sum = WeightedSum(*scene, vpls, v, members[i], ls.weights).Max();
        lit += sum > 0 && tree.nodes()[i].subsurface;
        if (sum > NodeErrorBound(v, tree, uint32_t(i), ls) * 1.001 + 1e-9 && ++violations < 5)
          ADD_FAILURE() << "node " << i << (tree.nodes()[i].subsurface ? " (subsurface)" : "") << ": sum " << sum;
      }
    MultidimSettings ms{.weights = ls.weights, .subsurface = &transit};
    GatherTree gather(vpss, 1);
    for (uint32_t g = 0; g < gather.nodes().size(); ++g) {
      const GatherNode& G = gather.nodes()[g];
      for (size_t l = 0; l < tree.nodes().size(); l += 3) {
        if (G.leaf && tree.nodes()[l].leaf) continue;
        Color total;
        for (uint32_t k = G.first; k < G.first + G.count; ++k)
          total += WeightedSum(*scene, vpls, vpss[gather.order()[k]], members[l], ms.weights);
        if (total.Max() > PairErrorBound(vpss, gather, g, tree, uint32_t(l), ms) * 1.001 + 1e-9 && ++violations < 5)
          ADD_FAILURE() << "gather " << g << ", light " << l << ": sum " << total.Max();
      }
    }
  }
  EXPECT_GT(lit, 500) << "subsurface pairs carry light";
  EXPECT_EQ(violations, 0);
}

TEST(ClusterBounds, GatherLightPairBoundCoversEveryPair) {
  Fixture f = Builtin(64, 1500, 1);
  MultidimSettings s{.weights = {.c_clamp = 50.f, .c_d = 1}};
  const auto& nodes = f.tree.nodes();
  std::vector<std::vector<uint32_t>> members = Members(f.tree);
  int checked = 0, violations = 0;
  int mapped = 0;
  // GGX's lobe bound is rational (its tail is polynomial), Ward's Gaussian;
  // a rough dielectric has none: its clusters take cube maps.
  RoughConductor ggx(Microfacet(MicrofacetType::kGGX, 0.02f, 0.02f), ConductorIor{}, MakeConstant(Color(0.9f)));
  DielectricParams glass{.eta = 1.5f, .specular_reflectance = MakeConstant(Color(1.f)),
                         .specular_transmittance = MakeConstant(Color(1.f))};
  RoughDielectric rough_glass(glass, Microfacet(MicrofacetType::kBeckmann, 0.05f, 0.05f));
  int lobed[kLobeShapes] = {0, 0};
  for (int trial = 0; trial < 10; ++trial) {
    // The last trials: glossy clusters, by their lobe bounds (Ward, GGX), then
    // large enough for cube-map bounds (rough glass).
    std::vector<Vps> vps = trial < 6    ? RandomVps(*f.scene, 16 + trial * 8)
                           : trial == 6 ? RandomVps(*f.scene, 48, true)
                           : trial == 7 ? RandomVps(*f.scene, 48, true, &ggx)
                                        : RandomVps(*f.scene, 32 << (trial - 8), true, &rough_glass);
    for (Vps& v : vps) v.S = Color(1.f / 16) * v.alpha_m;
    GatherTree gather(vps, uint64_t(trial));
    for (uint32_t g = 0; g < gather.nodes().size(); ++g) {
      const GatherNode& G = gather.nodes()[g];
      mapped += G.map != GatherNode::kNoMap;
      for (int k = 0; k < kLobeShapes; ++k) lobed[k] += G.lobes[k].peak > 0 && G.count >= 16;
      for (size_t l = 0; l < nodes.size(); l += 37) {
        float bound = PairErrorBound(vps, gather, g, f.tree, uint32_t(l), s);
        Color total;
        for (uint32_t k = G.first; k < G.first + G.count; ++k)
          total += WeightedSum(*f.scene, f.vpls, vps[gather.order()[k]], members[l], s.weights);
        double sum = total.Max();
        if (G.leaf && nodes[l].leaf) continue;
        ++checked;
        if (sum > bound * 1.001 + 1e-9 && ++violations < 5)
          ADD_FAILURE() << "gather " << g << " (" << G.count << " VPSs), light " << l << ": sum " << sum << " > bound " << bound;
      }
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_GT(checked, 1000);
  EXPECT_GE(mapped, 8);
  EXPECT_GE(lobed[int(LobeShape::kGaussian)], 3);
  EXPECT_GE(lobed[int(LobeShape::kRational)], 3);
}

TEST(ClusterBounds, WeightFoldedBoundsCoverEveryBidirectionalPair) {
  // bdlc's gather clusters bound w M by P_{j−1} min(M̂, Γ_j) for VPSs past
  // the first (ALGORITHM.md §5): still above every weighted pair.
  // (gather_tree_test shows the fold tightening a glossy VPS's bound.)
  Fixture f = Builtin(64, 1500, 1);
  WeightSettings ws{.c_clamp = 0.005, .c_d = 1};
  MultidimSettings s{.weights = ws};
  const auto& nodes = f.tree.nodes();
  std::vector<std::vector<uint32_t>> members = Members(f.tree);
  int checked = 0, violations = 0, later = 0, folded = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Vps> vps = EyePathVps(*f.scene, 80 + 40 * trial, ws, uint64_t(trial));
    for (const Vps& v : vps) {
      later += !v.weights.first;
      folded += !std::isinf(v.weights.gamma);
    }
    GatherTree gather(vps, uint64_t(trial));
    for (uint32_t g = 0; g < gather.nodes().size(); ++g) {
      const GatherNode& G = gather.nodes()[g];
      for (size_t l = 0; l < nodes.size(); l += 97) {
        if (G.leaf && nodes[l].leaf) continue;
        float bound = PairErrorBound(vps, gather, g, f.tree, uint32_t(l), s);
        Color total;
        for (uint32_t k = G.first; k < G.first + G.count; ++k)
          total += WeightedSum(*f.scene, f.vpls, vps[gather.order()[k]], members[l], ws);
        ++checked;
        if (total.Max() > bound * 1.001 + 1e-9 && ++violations < 5)
          ADD_FAILURE() << "gather " << g << " (" << G.count << " VPSs), light " << l << ": sum "
                        << total.Max() << " > bound " << bound;
      }
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_GT(checked, 1000);
  EXPECT_GT(later, 20) << "eye paths must go on past their first VPS";
  EXPECT_GT(folded, 10) << "some VPSs must have a finite Γ";
  RecordProperty("later_vps", later);
  RecordProperty("finite_gamma_vps", folded);
  RecordProperty("pairs_checked", checked);
}

TEST(ClusterBounds, BoundsCoverEveryPairOfMediumVplsAndVps) {
  // In forward-scattering fog (HG g = 0.9) and in the cloth (Gaussian
  // fibers along a tiled, warped orientation grid): cube maps and phase
  // bounds over cones of medium VPL clusters, phase bounds of medium VPS
  // clusters, τ̂ = 1 — every pair bound above its members' weighted sum
  // (bdlc's weights, visibility and transmittance taken as 1). The cloth's
  // spot light is unclamped: clusters holding it exceed S I C_clamp.
  SceneLoadOptions options;
  options.defines = {{"res", "16"}};
  std::unique_ptr<Scene> scenes[] = {
      test::LoadXml(test::MediumFurnace(R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="2"/>
        <float name="albedo" value="0.9"/><phase type="hg"><float name="g" value="0.9"/></phase></medium>)", 16)),
      LoadScene(std::string(BDLC_SOURCE_DIR) + "/scenes/media/cloth.xml", options)};
  scenes[1]->Finalize();
  WeightSettings ws{.c_clamp = 0.05, .c_d = 1};
  MultidimSettings s{.weights = ws};
  LightcutSettings ls{.weights = ws};
  for (const auto& scene : scenes) {
    VplSet vpls = TraceVpls(*scene, {.target_vpls = 1500, .seed = 11});
    LightTree tree = BuildLightTree(*scene, vpls, 1, 4);
    const auto& nodes = tree.nodes();
    std::vector<std::vector<uint32_t>> members = Members(tree);
    int medium_vpls = 0, medium_vps = 0, checked = 0, violations = 0, above_clamp = 0;
    bool delta_light = false;
    for (const auto& light : scene->lights()) delta_light |= light->IsDelta();
    for (const Vpl& v : vpls.vpls) medium_vpls += v.kind == VplKind::kMedium;
    std::vector<Vps> vps = EyePathVps(*scene, 60, ws, 3);
    for (const Vps& v : vps) medium_vps += v.InMedium();
    GatherTree gather(vps, 3);
    for (uint32_t g = 0; g < gather.nodes().size(); g += 3) {
      const GatherNode& G = gather.nodes()[g];
      for (size_t l = 0; l < nodes.size(); l += 29) {
        if (G.leaf && nodes[l].leaf) continue;
        float bound = PairErrorBound(vps, gather, g, tree, uint32_t(l), s);
        Color total;
        for (uint32_t k = G.first; k < G.first + G.count; ++k)
          total += WeightedSum(*scene, vpls, vps[gather.order()[k]], members[l], ws);
        ++checked;
        above_clamp += total.Max() > G.S.Max() * nodes[l].I.Max() * float(ws.c_clamp) * 1.001f;
        if (total.Max() > bound * 1.001 + 1e-9 && ++violations < 5)
          ADD_FAILURE() << "gather " << g << " (" << G.count << " VPSs), light " << l << ": sum "
                        << total.Max() << " > bound " << bound;
        if (G.leaf && !nodes[l].leaf) {
          const Vps& v = vps[G.rep];
          float node_bound = NodeErrorBound(v, tree, uint32_t(l), ls);
          if (WeightedSum(*scene, vpls, v, members[l], ws).Max() > node_bound * 1.001 + 1e-9 && ++violations < 5)
            ADD_FAILURE() << "VPS " << G.rep << ", light " << l << " above its node bound";
        }
      }
    }
    EXPECT_EQ(violations, 0);
    EXPECT_GT(checked, 1000);
    EXPECT_GT(medium_vpls, 500) << "the light pass must scatter in the medium";
    EXPECT_GT(medium_vps, 60) << "eye paths must make VPSs in the medium";
    EXPECT_GT(tree.maps().size(), 20u) << "anisotropic medium clusters take cube maps";
    if (delta_light) EXPECT_GT(above_clamp, 0) << "pairs with the delta light must test its unclamped bound";
    else EXPECT_EQ(above_clamp, 0);
  }
}

// One multidimensional cut per pixel against the exhaustive sum, at 24²,
// 3000 VPLs, 4 eye paths: the fraction of pixels within 2 %, the median and
// 99th-percentile relative errors (recorded as test properties).
struct CutAccuracy {
  double within = 0, median = 0, p99 = 0, energy = 0;
  uint64_t pairs = 0, cuts = 0;
};
CutAccuracy MultidimensionalAgainstExhaustive(float error, bool bidirectional = false) {
  Fixture f = Builtin(24, 3000, 1);
  VplRenderSettings r{.eye_paths = 4, .seed = 3, .max_depth = -1, .weights = {.c_clamp = 50.f, .c_d = 1},
                      .bidirectional = bidirectional};
  VplExhaustive exact(*f.scene, f.vpls, r);
  VplLightcutSettings ls{.render = r, .error = error, .max_cut = 20000};
  ls.multidimensional = true;
  VplLightcuts cuts(*f.scene, f.vpls, f.tree, ls);
  ImageRenderStats stats;
  Image a = RenderImage(exact, 24, 24, 8, 0, nullptr);
  Image b = RenderImage(cuts, 24, 24, 8, 0, &stats);
  std::vector<float> rel;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    rel.push_back(std::abs(a.pixels[i].Max() - b.pixels[i].Max()) / std::max(a.pixels[i].Max(), 1e-6f));
  std::sort(rel.begin(), rel.end());
  CutAccuracy c;
  c.within = double(std::count_if(rel.begin(), rel.end(), [](float x) { return x <= 0.02f; })) / rel.size();
  c.median = rel[rel.size() / 2];
  c.p99 = rel[rel.size() * 99 / 100];
  c.energy = CompareImages(b, a).energy_ratio;
  c.pairs = stats.counters.pairs;
  c.cuts = stats.counters.cuts;
  ::testing::Test::RecordProperty("fraction_within_error", std::to_string(c.within));
  ::testing::Test::RecordProperty("relative_error_median", std::to_string(c.median));
  ::testing::Test::RecordProperty("relative_error_p99", std::to_string(c.p99));
  ::testing::Test::RecordProperty("pairs", std::to_string(c.pairs));
  return c;
}

TEST(Lightcuts, MultidimensionalCutsMatchExhaustiveSumAsMeasured) {
  // Measured: 70 % of pixels within 2 %, median 1.3 %, 99 % within 7.4 %
  // (per-VPS cuts: 94 %, 0.7 %, 3.2 %, with 2.6× the pairs); at 16² and 64
  // eye paths: 72 % within 2 %, median 1.1 %, 99 % within 7.9 %, with 18×
  // fewer pairs than per-VPS cuts (99.6 % within 2 %). Each pair's bound is
  // below 2 % of the pixel, but one cut sums ~10^3 pair errors where per-VPS
  // cuts average 64 independent cuts.
  CutAccuracy c = MultidimensionalAgainstExhaustive(0.02f);
  EXPECT_GE(c.within, 0.65);
  EXPECT_LE(c.p99, 0.10);
  EXPECT_NEAR(c.energy, 1.0, 0.02);
  EXPECT_LE(c.cuts, 24u * 24u) << "at most one cut per pixel";
  EXPECT_GT(c.cuts, 24u * 20u);
}

TEST(Lightcuts, MultidimensionalCutsWithBidirectionalWeightsMatchExhaustiveSumAsMeasured) {
  // bdlc: the pixel's VPSs along its eye paths in one gather tree, the
  // weights folded into the bounds (ALGORITHM.md §5). Measured: 69 % of
  // pixels within 2 %, median 1.3 %, 99 % within 7.6 % (vpl: 70 %, 1.3 %,
  // 7.4 %), with 321,698 pairs.
  CutAccuracy c = MultidimensionalAgainstExhaustive(0.02f, true);
  EXPECT_GE(c.within, 0.6);
  EXPECT_LE(c.p99, 0.12);
  EXPECT_NEAR(c.energy, 1.0, 0.02);
}

TEST(Lightcuts, MultidimensionalCutsAtAQuarterOfTheErrorMatchForNearlyAllPixels) {
  // A pixel's error is a sum of pair errors: a pair threshold of 0.5 %
  // keeps nearly all pixels within 2 %. Measured: 95.7 % within 2 %, median
  // 0.5 %, 99 % within 2.8 %, with 2.3× the pairs at 2 % (per-VPS cuts at
  // 2 %: 93.6 % with 2.6×); at 1 %: 85.8 %, 1.5×. At 16² and 64 eye paths:
  // 91.8 % within 2 %, 99 % within 3.1 %, with 2.0× the pairs at 2 % (per-VPS
  // cuts: 99.6 % with 18×).
  CutAccuracy c = MultidimensionalAgainstExhaustive(0.005f);
  EXPECT_GE(c.within, 0.93);
  EXPECT_LE(c.p99, 0.04);
  EXPECT_NEAR(c.energy, 1.0, 0.01);
}

TEST(Lightcuts, MultidimensionalCutWorkIsBoundedAndScalesWithTheError) {
  // Not only recorded: a solver that refined every cut toward the leaves
  // would evaluate up to 3000 VPLs × 4 VPSs = 12,000 pairs per pixel.
  // Measured at 24², 3000 VPLs, 4 eye paths: 524 pairs and a mean cut of
  // ~520 per pixel at 2 %, 2.36× the pairs at 0.5 %.
  Fixture f = Builtin(24, 3000, 1);
  VplRenderSettings r{.eye_paths = 4, .seed = 3, .max_depth = -1, .weights = {.c_clamp = 50.f, .c_d = 1}};
  auto run = [&](float error, double mean_cut_limit, uint64_t at_max_limit) {
    VplLightcutSettings ls{.render = r, .error = error, .max_cut = 20000};
    ls.multidimensional = true;
    VplLightcuts cuts(*f.scene, f.vpls, f.tree, ls);
    ImageRenderStats stats;
    RenderImage(cuts, 24, 24, 8, 0, &stats);
    const RenderCounters& c = stats.counters;
    EXPECT_LE(c.cuts_at_max, at_max_limit) << error;
    EXPECT_LT(double(c.cut_total) / double(c.cuts), mean_cut_limit) << error;
    return double(c.pairs) / (24 * 24);
  };
  // At 0.5 % the mean cut is 1252 and one pixel of 576 reaches max_cut.
  double coarse = run(0.02f, 800, 0), fine = run(0.005f, 2000, 2);
  EXPECT_LT(coarse, 800) << "pairs per pixel at 2 %";
  EXPECT_GT(coarse, 100) << "pairs per pixel at 2 %: a cut this small cannot reach 2 %";
  EXPECT_GT(fine / coarse, 1.5);
  EXPECT_LT(fine / coarse, 3.5);
}

TEST(Lightcuts, MatchExhaustiveSumWithinTheErrorForNearlyAllPixels) {
  Fixture f = Builtin(24, 3000, 1);
  VplRenderSettings r{.eye_paths = 4, .seed = 3, .max_depth = -1, .weights = {.c_clamp = 50.f, .c_d = 1}};
  VplExhaustive exact(*f.scene, f.vpls, r);
  VplLightcuts cuts(*f.scene, f.vpls, f.tree,
                    {.render = r, .error = 0.02f, .max_cut = 20000, .multidimensional = false});
  ImageRenderStats stats;
  Image a = RenderImage(exact, 24, 24, 8, 0, nullptr);
  Image b = RenderImage(cuts, 24, 24, 8, 0, &stats);
  int within = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    float ea = a.pixels[i].Max(), eb = b.pixels[i].Max();
    if (std::abs(ea - eb) <= 0.02f * ea + 1e-4f) ++within;
  }
  double fraction = double(within) / a.pixels.size();
  std::vector<float> rel;
  for (size_t i = 0; i < a.pixels.size(); ++i) rel.push_back(std::abs(a.pixels[i].Max() - b.pixels[i].Max()) / std::max(a.pixels[i].Max(), 1e-6f));
  std::sort(rel.begin(), rel.end());
  RecordProperty("relative_error_p99", std::to_string(rel[rel.size() * 99 / 100]));
  RecordProperty("fraction_within_error", std::to_string(fraction));
  // Each cluster's bound is below 2 % of the estimate, so a pixel's total
  // error may exceed 2 % where several clusters err the same way. Measured
  // at 24², 3000 VPLs: 93.6 % of pixels within 2 %, 99 % within 3.3 %,
  // median 0.7 %, maximum 6.3 %.
  EXPECT_GE(fraction, 0.90) << "pixels within 2 % of the exhaustive sum";
  EXPECT_LE(rel[rel.size() * 99 / 100], 0.04);
  ImageMetrics m = CompareImages(b, a);
  EXPECT_NEAR(m.energy_ratio, 1.0, 0.01);
  double mean_cut = double(stats.counters.cut_total) / double(stats.counters.cuts);
  RecordProperty("mean_cut", std::to_string(mean_cut));
  EXPECT_LT(mean_cut, 0.5 * f.vpls.vpls.size()) << "the cut must be much smaller than the VPL count";
}

}  // namespace
}  // namespace bdlc
