// Throughput of the foundations on the built-in scene: closest-hit camera
// rays, random shadow rays, and path-traced camera samples.
//   build/release/tests/render_bench [--benchmark_filter=...]
#include <atomic>
#include <chrono>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "renderer/core/rng.h"
#include "renderer/integrators/path_tracer.h"
#include "renderer/lightcuts/light_tree.h"
#include "renderer/lights/area_light.h"
#include "renderer/render/render_image.h"
#include "renderer/scene/loader/scene_loader.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/frame/vpl_frame.h"
#include "renderer/vpl/vpl_pass.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

const Scene& Builtin() { return test::BuiltinScene(); }

// The built-in scene with its camera at 64×64: what the solve benchmarks
// render (the whole view, not a corner of the 512×512 one).
const Scene& Builtin64() { return test::BuiltinScene(64); }

// Camera rays through random pixel positions: Embree closest-hit rate.
void BM_PrimaryRays(benchmark::State& state) {
  const Scene& scene = Builtin();
  Sampler s(1, 1, 1, 1);
  std::vector<Ray> rays(1 << 16);
  for (Ray& r : rays) {
    Vec2 u = s.Next2D();
    r = scene.camera().GenerateRay(Vec2(u.x * 512, u.y * 512), s.Next2D());
  }
  size_t i = 0, hits = 0;
  for (auto _ : state) {
    hits += scene.Intersect(rays[i++ & (rays.size() - 1)]).has_value();
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("rays/s");
}
BENCHMARK(BM_PrimaryRays);

// Shadow rays between random visible points and random points on the light:
// the any-hit rate that bounds every many-light method on this scene.
void BM_ShadowRays(benchmark::State& state) {
  const Scene& scene = Builtin();
  Sampler s(2, 2, 2, 2);
  const Light* light = scene.lights()[0].get();
  std::vector<Ray> rays;
  while (rays.size() < (1 << 16)) {
    Vec2 u = s.Next2D();
    auto hit = scene.Intersect(scene.camera().GenerateRay(Vec2(u.x * 512, u.y * 512), {}));
    if (!hit) continue;
    LightSample ls = light->SampleLi(hit->p, s.Next2D());
    if (ls.pdf <= 0) continue;
    rays.push_back(hit->SpawnRayTo(ls.p));
  }
  size_t i = 0, blocked = 0;
  for (auto _ : state) blocked += scene.Occluded(rays[i++ & (rays.size() - 1)]);
  benchmark::DoNotOptimize(blocked);
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("rays/s");
}
BENCHMARK(BM_ShadowRays);

// Path-traced camera samples (NEE + MIS, Russian roulette), one thread.
void BM_PathTracingSamples(benchmark::State& state) {
  const Scene& scene = Builtin();
  PathTracer pt(scene, {.spp = 16, .max_depth = -1, .rr_depth = 5, .seed = 0});
  RenderCounters c;
  int pixel = 0;
  for (auto _ : state) {
    int p = pixel++ % (512 * 512);
    benchmark::DoNotOptimize(pt.RenderPixel(p % 512, p / 512, &c));
  }
  state.SetItemsProcessed(state.iterations() * 16);
  state.counters["rays_per_sample"] =
      benchmark::Counter(double(c.rays + c.shadow_rays) / double(c.camera_samples));
  state.SetLabel("samples/s");
}
BENCHMARK(BM_PathTracingSamples);

// The whole 128×128 image on all threads, as `bdlc render` does it.
void BM_PathTracingImageAllThreads(benchmark::State& state) {
  const Scene& scene = Builtin();
  PathTracer pt(scene, {.spp = 16, .max_depth = -1, .rr_depth = 5, .seed = 0});
  for (auto _ : state) {
    ImageRenderStats stats;
    Image img = RenderImage(pt, 128, 128, 16, 0, &stats);
    benchmark::DoNotOptimize(img.pixels.data());
  }
  state.SetItemsProcessed(state.iterations() * 128 * 128 * 16);
  state.SetLabel("samples/s");
}
BENCHMARK(BM_PathTracingImageAllThreads)->Unit(benchmark::kMillisecond)->UseRealTime();

// Pass 1: light paths to VPLs on all threads (VPLs/s).
void BM_VplPass(benchmark::State& state) {
  const Scene& scene = Builtin();
  uint64_t n = uint64_t(state.range(0));
  size_t made = 0;
  for (auto _ : state) made += TraceVpls(scene, {.target_vpls = n, .seed = 1}).vpls.size();
  state.SetItemsProcessed(int64_t(made));
  state.SetLabel("VPLs/s");
}
BENCHMARK(BM_VplPass)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

// Light tree build with its cube maps, all threads (VPLs/s); O(n log n).
void BM_LightTreeBuild(benchmark::State& state) {
  VplSet set = TraceVpls(Builtin(), {.target_vpls = uint64_t(state.range(0)), .seed = 1});
  for (auto _ : state) {
    LightTree tree = BuildLightTree(Builtin(), set, 1);
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  state.SetItemsProcessed(int64_t(state.iterations() * set.vpls.size()));
  state.counters["bytes_per_vpl"] =
      double(set.bytes() + BuildLightTree(Builtin(), set, 1).bytes()) / double(set.vpls.size());
  state.SetLabel("VPLs/s");
}
BENCHMARK(BM_LightTreeBuild)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// The same for scenes/boxes/glossy-box.xml, whose GGX floor, wall and
// blocks make most VPLs glossy: what its cube maps cost.
void BM_LightTreeBuildGlossyBox(benchmark::State& state) {
  static const std::unique_ptr<Scene> scene = [] {
    auto s = LoadScene(BDLC_SOURCE_DIR "/scenes/boxes/glossy-box.xml");
    s->Finalize();
    return s;
  }();
  VplSet set = TraceVpls(*scene, {.target_vpls = uint64_t(state.range(0)), .seed = 1});
  for (auto _ : state) {
    LightTree tree = BuildLightTree(*scene, set, 1);
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  state.SetItemsProcessed(int64_t(state.iterations() * set.vpls.size()));
  state.SetLabel("VPLs/s");
}
BENCHMARK(BM_LightTreeBuildGlossyBox)->Arg(1000000)->Unit(benchmark::kMillisecond);


// Shadow rays from random visible points to random VPLs of `set`, traced on
// all threads: the any-hit rate a many-light solve is measured against.
double ShadowRaysPerSecondToVpls(const Scene& scene, const VplSet& set) {
  Sampler s(3, 3, 3, 3);
  std::vector<Ray> rays;
  while (rays.size() < (1 << 18)) {
    Vec2 u = s.Next2D();
    auto hit = scene.Intersect(scene.camera().GenerateRay(Vec2(u.x * scene.camera().width(), u.y * scene.camera().height()), {}));
    if (!hit) continue;
    const Vpl& v = set.vpls[std::min(set.vpls.size() - 1, size_t(s.Next1D() * set.vpls.size()))];
    if (v.kind == VplKind::kInfinite) continue;
    rays.push_back(hit->SpawnRayTo(v.p));
  }
  std::atomic<size_t> blocked{0};
  auto t0 = std::chrono::steady_clock::now();
  for (int pass = 0; pass < 4; ++pass) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096), [&](const auto& r) {
      size_t b = 0;
      for (size_t i = r.begin(); i < r.end(); ++i) b += scene.Occluded(rays[i]);
      blocked += b;
    });
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  benchmark::DoNotOptimize(blocked.load());
  return 4.0 * double(rays.size()) / seconds;
}

// The shadow-ray limit of a render (issue 23): random VPS→VPL shadow rays
// per second in the built-in Cornell box at 512², on all threads, to the
// VPLs of the paper's pass (10^6). A render's `shadow_rays` divided by this
// rate is the time its rays alone would take; its pixel pass over that is
// how far the solve is from the ray limit.
void BM_ShadowRaysToVplsAllThreads(benchmark::State& state) {
  const Scene& scene = Builtin();
  static const VplSet set = TraceVpls(scene, {.target_vpls = 1000000, .seed = 1});
  double rate = 0;
  for (auto _ : state) rate = ShadowRaysPerSecondToVpls(scene, set);
  state.counters["shadow_rays_per_second"] = rate;
  state.SetLabel("rays/s (counter)");
}
BENCHMARK(BM_ShadowRaysToVplsAllThreads)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// The vpl method's pixel pass over the whole 64×64 view of the built-in
// scene, all threads: pixels/s, pairs/s, mean cut, and the pass against the
// shadow-ray limit (random VPS→VPL shadow rays per second ÷ pairs per
// second, same scene, same threads; 1 would be a solve that costs only its
// rays). One run covers 10^4, 10^5 and 10^6 VPLs.
void RunSolve(benchmark::State& state, const Scene& scene, int eye_paths, bool multidimensional) {
  VplFrameSettings fs;
  fs.vpls = uint64_t(state.range(0));
  VplFrame frame = PrepareVplFrame(scene, fs);
  VplLightcutSettings ls;
  ls.render = {.eye_paths = eye_paths, .seed = 0, .max_depth = -1, .weights = {.c_clamp = frame.c_clamp, .c_d = 1}};
  ls.floor = 0.01f * frame.adaptation;
  ls.multidimensional = multidimensional;
  uint64_t pairs = 0, cut = 0;
  double seconds = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    VplLightcuts lc(scene, frame.vpls, frame.tree, ls);
    ImageRenderStats stats;
    Image img = RenderImage(lc, scene.camera().width(), scene.camera().height(), 16, 0, &stats);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(img.pixels.data());
    pairs += stats.counters.pairs;
    cut = stats.counters.cut_total / std::max<uint64_t>(1, stats.counters.cuts);
  }
  double pair_rate = double(pairs) / seconds;
  double shadow_rate = ShadowRaysPerSecondToVpls(scene, frame.vpls);
  state.SetItemsProcessed(state.iterations() * scene.camera().width() * scene.camera().height());
  state.counters["pairs_per_second"] = pair_rate;
  state.counters["shadow_rays_per_second"] = shadow_rate;
  state.counters["mean_cut"] = double(cut);
  state.counters["shadow_ray_limit_ratio"] = shadow_rate / pair_rate;
  state.SetLabel("pixels/s");
}

// One multidimensional cut per pixel at the paper's 64 eye paths (default).
void BM_MultidimSolve(benchmark::State& state) { RunSolve(state, Builtin64(), 64, true); }
BENCHMARK(BM_MultidimSolve)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// One lightcut per VPS (cut: vps), at 8 eye paths.
void BM_LightcutSolve(benchmark::State& state) { RunSolve(state, Builtin64(), 8, false); }
BENCHMARK(BM_LightcutSolve)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The multidimensional solve on a heavier public scene (~250 k triangles,
// GGX and Beckmann metals, 5 area lights) at 64×64: shadow rays cost more
// there, so the same solve is nearer its shadow-ray limit.
void BM_MultidimSolveSpaceship(benchmark::State& state) {
  static std::unique_ptr<Scene> scene = []() -> std::unique_ptr<Scene> {
    std::string dir = test::SharedScenes();
    if (dir.empty()) return nullptr;
    auto s = LoadScene(dir + "/spaceship/spaceship.xml", {.defines = {}, .lenient = true});
    CameraParams cp = s->camera().params();
    cp.width = cp.height = 64;
    s->SetCamera(cp);
    s->Finalize();
    return s;
  }();
  if (!scene) {
    state.SkipWithError("../shared/scenes is absent: no spaceship scene");
    return;
  }
  RunSolve(state, *scene, 64, true);
}
BENCHMARK(BM_MultidimSolveSpaceship)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace bdlc

BENCHMARK_MAIN();
