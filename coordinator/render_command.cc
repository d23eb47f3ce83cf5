#include "coordinator/render_command.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "coordinator/progress_bar.h"
#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"
#include "renderer/integrators/path_tracer.h"
#include "renderer/render/render_image.h"
#include "renderer/render/render_settings.h"
#include "renderer/scene/loader/scene_loader.h"

namespace bdlc {
namespace {

RenderSettings ResolveSettings(const RenderCommandOptions& o) {
  RenderSettings s;
  for (const std::string& c : o.configs) s.LoadYaml(c);
  for (const std::string& kv : o.sets) {
    size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      ThrowInputError("--set " + kv, "expected key=value");
    s.Set(kv.substr(0, eq), kv.substr(eq + 1), "--set " + kv);
  }
  if (o.method) s.Set("method", *o.method, "--method");
  if (o.spp) s.Set("spp", std::to_string(*o.spp), "--spp");
  if (o.threads) s.Set("threads", std::to_string(*o.threads), "--threads");
  if (o.max_depth) s.Set("max_depth", std::to_string(*o.max_depth), "--max-depth");
  if (o.seed) s.seed = *o.seed;
  if (o.resolution) {
    const std::string& r = *o.resolution;
    size_t x = r.find('x');
    if (x == std::string::npos) ThrowInputError("--res " + r, "expected WIDTHxHEIGHT, e.g. 512x512");
    s.Set("width", r.substr(0, x), "--res " + r);
    s.Set("height", r.substr(x + 1), "--res " + r);
  }
  return s;
}

std::string DescribeOutput(const std::string& exr) {
  std::filesystem::path p(exr);
  return p.replace_extension(".png").string();
}

}  // namespace

int RunRender(const RenderCommandOptions& o) {
  auto t0 = std::chrono::steady_clock::now();
  RenderSettings settings = ResolveSettings(o);

  std::unique_ptr<Scene> scene;
  if (o.scene.empty()) {
    spdlog::info("rendering the built-in scene");
    scene = MakeBuiltinScene();
  } else {
    scene = LoadScene(o.scene, SceneLoadOptions{o.defines, o.lenient});
  }
  if (settings.width || settings.height) {
    CameraParams cp = scene->camera().params();
    cp.width = settings.width.value_or(cp.width);
    cp.height = settings.height.value_or(cp.height);
    scene->SetCamera(cp);
  }
  scene->Finalize();
  double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const SceneHints& hints = scene->hints();
  PathTracerSettings pt;
  pt.spp = settings.spp.value_or(hints.spp > 0 ? hints.spp : 64);
  pt.max_depth = settings.max_depth.value_or(hints.max_depth);
  pt.rr_depth = settings.rr_depth.value_or(hints.rr_depth);
  pt.seed = settings.seed.value_or(hints.seed.value_or(0));
  PathTracer integrator(*scene, pt);

  int w = scene->camera().width(), h = scene->camera().height();
  spdlog::info("{}: {}x{}, {} spp, max depth {}, seed {}", integrator.name(), w, h, pt.spp,
               pt.max_depth, pt.seed);
  ProgressBar bar;
  ImageRenderStats stats;
  Image image = RenderImage(integrator, w, h, settings.tile_size, settings.threads, &stats,
                            [&](size_t done, size_t total, const RenderCounters& c) {
                              bar.Update(done, total, c.rays + c.shadow_rays);
                            });
  bar.Finish();
  double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  size_t nonfinite = CountNonFinite(image);
  if (nonfinite) spdlog::error("{} pixels are not finite: this is a bug, please report it", nonfinite);

  nlohmann::json settings_json = {{"spp", pt.spp},           {"max_depth", pt.max_depth},
                                  {"rr_depth", pt.rr_depth}, {"seed", pt.seed},
                                  {"tile_size", settings.tile_size}};
  ImageMetadata meta = {
      {"method", integrator.name()},
      {"scene", o.scene.empty() ? "builtin" : o.scene},
      {"settings", settings_json.dump()},
      {"seed", std::to_string(pt.seed)},
      {"filter", scene->filter().Describe()},
      {"seconds", nlohmann::json({{"total", total_seconds}, {"load", load_seconds},
                                  {"pixel_pass", stats.seconds}})
                      .dump()},
  };
  WriteExr(o.output, image, meta);
  spdlog::info("wrote {} ({:.2f} s, {:.2f} Mrays/s)", o.output, stats.seconds,
               (stats.counters.rays + stats.counters.shadow_rays) / stats.seconds * 1e-6);
  if (o.png) {
    WritePng(DescribeOutput(o.output), image);
    spdlog::info("wrote {}", DescribeOutput(o.output));
  }
  if (!o.stats_path.empty()) {
    unsigned hw = std::thread::hardware_concurrency();
    nlohmann::json j = {
        {"method", integrator.name()},
        {"scene", o.scene.empty() ? "builtin" : o.scene},
        {"width", w},
        {"height", h},
        {"spp", pt.spp},
        {"seed", pt.seed},
        {"seconds",
         {{"total", total_seconds}, {"load", load_seconds}, {"vpl_pass", 0.0},
          {"pixel_pass", stats.seconds}, {"broadcast", 0.0}}},
        {"vpls", 0},
        {"eye_paths_per_pixel", pt.spp},
        {"vps_per_pixel", 0},
        {"cut_size", {{"mean", 0}, {"max", 0}}},
        {"pairs_evaluated", 0},
        {"rays", stats.counters.rays + stats.counters.shadow_rays},
        {"closest_hit_rays", stats.counters.rays},
        {"shadow_rays", stats.counters.shadow_rays},
        {"camera_samples", stats.counters.camera_samples},
        {"nonfinite_samples", stats.counters.nonfinite_samples},
        {"shared_bytes", 0},
        {"nonfinite_pixels", nonfinite},
        {"mean_luminance", MeanLuminance(image)},
        {"threads", settings.threads > 0 ? unsigned(settings.threads) : hw},
        {"workers", 0},
        {"tiles", {{"total", stats.tiles}, {"rendered", stats.tiles}, {"from_journal", 0},
                   {"requeued", 0}}},
    };
    std::string tmp = o.stats_path + ".part";
    {
      std::ofstream out(tmp);
      if (!out) ThrowInputError(o.stats_path, "cannot write statistics file");
      out << j.dump(2) << "\n";
    }
    std::filesystem::rename(tmp, o.stats_path);
  }
  return nonfinite ? 3 : 0;
}

}  // namespace bdlc
