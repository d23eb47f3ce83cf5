#include "coordinator/render_command.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "coordinator/frame_assembly.h"
#include "coordinator/interrupt_signals.h"
#include "coordinator/journal.h"
#include "coordinator/private_dir.h"
#include "coordinator/preview.h"
#include "coordinator/progress_bar.h"
#include "coordinator/serve_frame.h"
#include "proto/wire_version.h"
#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"
#include "renderer/integrators/path_tracer.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/frame/frame_data.h"
#include "renderer/frame/render_frame.h"
#include "renderer/frame/scene_bundle.h"
#include "renderer/frame/vpl_frame.h"
#include "renderer/render/render_image.h"
#include "renderer/frame/render_settings.h"
#include "renderer/scene/loader/scene_loader.h"

namespace bdlc {
namespace {

RenderSettings ResolveSettings(const RenderCommandOptions& o) {
  RenderSettings s;
  for (const std::string& c : o.configs) s.LoadYaml(c);
  // What the command line sets is a usage error when wrong (exit 2); what
  // a config file sets is bad input (exit 1, with its file and line).
  auto flag = [&](const std::string& key, const std::string& value, const std::string& where) {
    try {
      s.Set(key, value, where);
    } catch (const UsageError&) {
      throw;
    } catch (const InputError& e) {
      throw UsageError("", e.what());
    }
  };
  for (const std::string& kv : o.sets) {
    size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set " + kv, "expected key=value");
    flag(kv.substr(0, eq), kv.substr(eq + 1), "--set " + kv);
  }
  if (o.method) flag("method", *o.method, "--method");
  if (o.spp) flag("spp", std::to_string(*o.spp), "--spp");
  if (o.threads) flag("threads", std::to_string(*o.threads), "--threads");
  if (o.max_depth) flag("max_depth", std::to_string(*o.max_depth), "--max-depth");
  if (o.seed) s.seed = *o.seed;
  if (o.vpls) flag("vpls", *o.vpls, "--vpls");
  if (o.eye_paths) flag("eye_paths", *o.eye_paths, "--eye-paths");
  if (o.error) flag("error", *o.error, "--error");
  if (o.max_cut) flag("max_cut", *o.max_cut, "--max-cut");
  if (o.resolution) {
    const std::string& r = *o.resolution;
    size_t x = r.find('x');
    if (x == std::string::npos) throw UsageError("--res " + r, "expected WIDTHxHEIGHT, e.g. 512x512");
    flag("width", r.substr(0, x), "--res " + r);
    flag("height", r.substr(x + 1), "--res " + r);
  }
  return s;
}

// What makes a render the same job as the one that wrote a journal:
// everything that decides its pixels, and nothing that does not (threads,
// workers, output names).
JobIdentity IdentityOf(const std::string& scene_digest, const RenderSettings& settings,
                       const RenderFrame& frame, int width, int height) {
  JobIdentity job;
  job.fields = {{"build", std::string(kBuildVersion)}, {"scene", scene_digest}};
  for (const auto& [key, value] : settings.Pairs())
    if (key != "threads" && key != "seed" && key != "width" && key != "height")
      job.fields.emplace_back("settings." + key, value);
  job.fields.emplace_back("seed", std::to_string(frame.seed));
  job.fields.emplace_back("max_depth", std::to_string(frame.max_depth));
  job.fields.emplace_back("size", std::to_string(width) + "x" + std::to_string(height));
  return job;
}

nlohmann::json WorkersJson(const std::vector<WorkerStats>& workers) {
  nlohmann::json a = nlohmann::json::array();
  for (const WorkerStats& w : workers)
    a.push_back({{"id", w.id}, {"tiles", w.tiles}, {"seconds", w.seconds},
                 {"rejected", w.rejected}, {"blocked", w.blocked}});
  return a;
}

std::string DescribeOutput(const std::string& exr) {
  std::filesystem::path p(exr);
  return p.replace_extension(".png").string();
}

}  // namespace

int RunRender(const RenderCommandOptions& o) {
  auto t0 = std::chrono::steady_clock::now();
  RenderSettings settings = ResolveSettings(o);
  if (!o.cuts_output.empty() && !RenderSettings::UsesVpls(settings.method))
    ThrowInputError("--cuts", "method {} makes no lightcuts: there are no cut sizes to write", settings.method);

  std::unique_ptr<Scene> loaded;
  if (o.scene.empty()) {
    spdlog::info("rendering the built-in scene");
    loaded = MakeBuiltinScene();
  } else {
    loaded = LoadScene(o.scene, SceneLoadOptions{o.defines, o.lenient});
  }
  std::unique_ptr<RenderFrame> rf = PrepareFrame(std::move(loaded), settings);
  const Scene* scene = rf->scene.get();
  const std::optional<VplFrame>& frame = rf->vpl;
  // Loading and finalising the scene: the preparation but for the VPL work.
  double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
                        (frame ? frame->vpls.seconds + frame->tree_seconds + frame->prepass_seconds : 0);
  uint64_t seed = rf->seed;
  int max_depth = rf->max_depth;
  const Integrator* integrator = rf->integrator.get();
  const PathTracerSettings& pt = rf->pt;
  nlohmann::json settings_json = {{"max_depth", max_depth}, {"seed", seed},
                                  {"tile_size", settings.tile_size}};
  if (!RenderSettings::UsesVpls(settings.method)) {
    settings_json["spp"] = pt.spp;
    settings_json["rr_depth"] = pt.rr_depth;
  } else {
    spdlog::info("vpl: {} VPLs from {} light paths in {:.2f} s{}, tree {:.2f} s, L_a {:.4g} ({}), "
                 "C_clamp {:.4g} ({})",
                 frame->vpls.vpls.size(), frame->vpls.paths, frame->vpls.seconds,
                 frame->vpls.importance
                     ? fmt::format(" (importance: kept {:.1f} % of candidates)", 100 * frame->vpls.acceptance)
                     : std::string(),
                 frame->tree_seconds, frame->adaptation, frame->adaptation_source, frame->c_clamp,
                 frame->clamp_source);
    if (frame->clamp_source == "unlit")
      spdlog::warn("the pre-pass found no reflected light to adapt to: not clamping "
                   "(set adaptation=L or clamp=C to choose)");
    settings_json.update({{"vpls", settings.vpls},     {"eye_paths", settings.eye_paths},
                          {"error", settings.error},   {"max_cut", settings.max_cut},
                          {"c_clamp", frame->c_clamp}, {"adaptation", frame->adaptation},
                          {"c_d", settings.c_d},       {"cut", settings.cut}});
    if (settings.method != "vpl") settings_json.update({{"c_mu", settings.c_mu}, {"c_m", settings.c_m}});
    if (settings.infinite_leaf > 0) settings_json["infinite_leaf"] = settings.infinite_leaf;
    if (settings.method != "vpl" && scene->has_subsurface())
      settings_json["subsurface_exits"] = settings.subsurface_exits;
  }

  int w = scene->camera().width(), h = scene->camera().height();
  spdlog::info("{}: {}x{}, max depth {}, seed {}", integrator->name(), w, h, max_depth, seed);
  bool distributed = o.workers > 0 || o.serve;
  // The scene's files and their digests: what workers rebuild the scene
  // from, and part of the job's identity in a journal.
  SceneBundle bundle;
  if (!o.scene.empty() && (distributed || !o.journal.empty()))
    bundle = BundleScene(o.scene, SceneLoadOptions{o.defines, o.lenient});

  std::vector<Tile> tiles = MakeTiles(w, h, settings.tile_size);
  std::unique_ptr<Journal> journal;
  Journal::Replay replay;
  if (!o.journal.empty()) {
    JobIdentity job = IdentityOf(o.scene.empty() ? "builtin" : bundle.Digest(), settings, *rf, w, h);
    journal = o.resume ? Journal::Resume(o.journal, job, tiles, &replay) : Journal::Create(o.journal, job);
  } else if (o.resume) {
    throw UsageError("--resume", "needs --journal DIR: the journal to resume");
  }
  FrameAssembly assembly(w, h, tiles, journal.get());
  for (const TileResult& t : replay.tiles) assembly.Restore(t);
  if (o.resume) {
    spdlog::info("resuming from {}: {} of {} tiles finished", journal->path(), assembly.restored(),
                 tiles.size());
    if (!replay.stopped.empty())
      spdlog::warn("journal {}: stopped at {}; its last {} bytes were dropped and those tiles are "
                   "rendered again", journal->path(), replay.stopped, replay.dropped_bytes);
  }

  ProgressBar bar(o.progress);
  Preview preview(o.preview, std::chrono::milliseconds(int64_t(o.preview_seconds * 1000)));
  auto pixel_start = std::chrono::steady_clock::now();
  std::optional<ServedFrame> served;
  InterruptSignals signals;
  try {
    if (assembly.Done()) {
      // Every tile came from the journal: nothing to serve or render.
    } else if (distributed) {
      // The frame's shared data, built once: workers repeat neither the VPL
      // pass nor the tree, and read no file of the scene themselves.
      auto b0 = std::chrono::steady_clock::now();
      std::string data = SerializeFrameData(MakeFrameData(bundle, *rf));
      spdlog::info("frame data: {:.1f} MB (scene {:.1f} MB) in {:.2f} s", data.size() * 1e-6,
                   bundle.bytes() * 1e-6,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - b0).count());
      ServeOptions so;
      so.lease_seconds = o.lease_seconds;
      so.progress = [&](const FrameAssembly& a, size_t active) {
        bar.Update(a.restored() + a.rendered(), a.tiles().size(), a.counters().rays + a.counters().shadow_rays,
                   int(active), a.restored());
        preview.Offer(a.image());
      };
      so.interrupted = [&] { return signals.received() != 0; };
      pixel_start = std::chrono::steady_clock::now();
      if (o.serve) {
        so.listen = o.listen;
        so.token = o.token;
        so.tls = o.tls;
        so.address_file = o.address_file;
        served = ServeFrame(std::move(data), &assembly, so);
      } else {
        // Local workers: a fresh token in a file only the user can read,
        // never on a command line that `ps` shows.
        PrivateDir dir;
        so.token = RandomToken();
        so.token_file = dir.Write("token", so.token + "\n");
        so.cache_dir = dir.path() + "/cache";
        so.local_workers = o.workers;
        so.threads = settings.threads;
        served = ServeFrame(std::move(data), &assembly, so);
        if (served->workers_ok != o.workers)
          spdlog::warn("{} of {} workers exited with an error", o.workers - served->workers_ok, o.workers);
      }
    } else {
      RenderTiles(*integrator, assembly.Missing(), settings.threads, [&](TileResult&& r) {
        if (signals.received()) throw Interrupted();
        assembly.Add(r);
        bar.Update(assembly.restored() + assembly.rendered(), tiles.size(),
                   assembly.counters().rays + assembly.counters().shadow_rays, -1, assembly.restored());
        preview.Offer(assembly.image());
      });
    }
  } catch (const Interrupted&) {
    bar.Finish();
    if (journal)
      spdlog::warn("interrupted: {} of {} tiles are in {}; run the same command with --resume to finish",
                   assembly.restored() + assembly.rendered(), tiles.size(), journal->path());
    else
      spdlog::warn("interrupted: no journal, nothing kept (--journal DIR makes a render resumable)");
    return kExitInterrupted;
  }
  ImageRenderStats stats;
  stats.counters = assembly.counters();
  stats.tiles = assembly.rendered();
  stats.seconds = served ? served->seconds
                         : std::chrono::duration<double>(std::chrono::steady_clock::now() - pixel_start).count();
  const Image& image = assembly.image();
  bar.Finish();
  double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  size_t nonfinite = CountNonFinite(image);
  if (nonfinite) spdlog::error("{} pixels are not finite: this is a bug, please report it", nonfinite);

  ImageMetadata meta = {
      {"method", integrator->name()},
      {"scene", o.scene.empty() ? "builtin" : o.scene},
      {"settings", settings_json.dump()},
      {"seed", std::to_string(seed)},
      {"filter", scene->filter().Describe()},
      {"seconds", nlohmann::json({{"total", total_seconds}, {"load", load_seconds},
                                  {"vpl_pass", frame ? frame->vpls.seconds + frame->tree_seconds : 0.0},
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
  if (!o.cuts_output.empty()) {
    Image cuts(w, h);
    const std::vector<uint32_t>& sizes = assembly.cut_sizes();
    for (size_t i = 0; i < sizes.size(); ++i) cuts.pixels[i] = Color(float(sizes[i]));
    WriteExr(o.cuts_output, cuts, {{"method", integrator->name()}, {"aov", "cut size: pairs evaluated per pixel, summed over its cuts"}});
    spdlog::info("wrote {}", o.cuts_output);
  }
  if (!o.stats_path.empty()) {
    unsigned hw = std::thread::hardware_concurrency();
    double pixels = double(w) * h;
    const RenderCounters& cut = stats.counters;
    double cuts = double(cut.cuts);
    nlohmann::json j = {
        {"method", integrator->name()},
        {"scene", o.scene.empty() ? "builtin" : o.scene},
        {"width", w},
        {"height", h},
        {"seed", seed},
        {"settings", settings_json},
        {"seconds",
         {{"total", total_seconds},
          {"load", load_seconds},
          {"vpl_pass", frame ? frame->vpls.seconds : 0.0},
          {"tree_build", frame ? frame->tree_seconds : 0.0},
          {"prepass", frame ? frame->prepass_seconds : 0.0},
          {"pixel_pass", stats.seconds},
          // Compressing the frame data once, plus the mean fetch of a worker.
          {"broadcast", served ? served->compress_seconds +
                                     (served->stats.broadcast.fetches
                                          ? served->stats.broadcast.seconds / double(served->stats.broadcast.fetches)
                                          : 0.0)
                               : 0.0}}},
        {"broadcast", served ? nlohmann::json{{"frame_bytes", served->frame_bytes},
                                              {"frame_compressed_bytes", served->frame_sent_bytes},
                                              {"compress_seconds", served->compress_seconds},
                                              {"fetches", served->stats.broadcast.fetches},
                                              {"raw_bytes", served->stats.broadcast.raw_bytes},
                                              {"sent_bytes", served->stats.broadcast.sent_bytes},
                                              {"fetch_seconds", served->stats.broadcast.seconds}}
                             : nlohmann::json(nullptr)},
        {"vpls", frame ? frame->vpls.vpls.size() : 0},
        {"clamp", frame ? nlohmann::json{{"adaptation_luminance", frame->adaptation},
                                         {"adaptation_source", frame->adaptation_source},
                                         {"c_clamp", std::isinf(frame->c_clamp)
                                                         ? nlohmann::json("off")
                                                         : nlohmann::json(frame->c_clamp)},
                                         {"c_clamp_source", frame->clamp_source},
                                         {"i_avg", frame->vpls.i_avg}}
                        : nlohmann::json(nullptr)},
        {"light_paths", frame ? frame->vpls.paths : 0},
        {"vpl_importance", frame ? nlohmann::json({{"used", frame->vpls.importance},
                                                   {"kept_fraction", frame->vpls.acceptance}})
                                 : nlohmann::json(nullptr)},
        {"light_vertices", frame ? frame->vpls.vertices : 0},
        {"eye_paths_per_pixel", frame ? settings.eye_paths : pt.spp},
        {"vps_per_pixel", double(cut.sensor_points) / pixels},
        {"pruned_subpaths_per_pixel", double(cut.pruned_subpaths) / pixels},
        {"medium_inconsistencies", stats.counters.medium_inconsistencies},
        {"cut_size",
         {{"mean", cuts > 0 ? double(cut.cut_total) / cuts : 0.0},
          {"max", cut.cut_max},
          {"at_max_cut", cut.cuts_at_max}}},
        {"pairs_evaluated", cut.pairs},
        {"rays", stats.counters.rays + stats.counters.shadow_rays},
        {"closest_hit_rays", stats.counters.rays},
        {"shadow_rays", stats.counters.shadow_rays},
        {"camera_samples", stats.counters.camera_samples},
        {"nonfinite_samples", stats.counters.nonfinite_samples},
        {"shared_bytes", frame ? frame->vpls.bytes() + frame->tree.bytes() : 0},
        {"bytes_per_vpl", frame && !frame->vpls.vpls.empty()
                              ? double(frame->vpls.bytes() + frame->tree.bytes()) /
                                    double(frame->vpls.vpls.size())
                              : 0.0},
        {"nonfinite_pixels", nonfinite},
        {"mean_luminance", MeanLuminance(image)},
        {"threads", settings.threads > 0 ? unsigned(settings.threads) : hw},
        {"workers", o.workers},
        {"results", served ? nlohmann::json{{"accepted", served->stats.accepted},
                                            {"duplicates", served->stats.duplicates},
                                            {"rejected", served->stats.rejected},
                                            {"rejected_by", served->stats.rejected_by},
                                            {"workers_joined", served->stats.joined},
                                            {"workers_ok", served->workers_ok}}
                           : nlohmann::json(nullptr)},
        {"per_worker", served ? WorkersJson(served->stats.workers) : nlohmann::json(nullptr)},
        {"tiles", {{"total", tiles.size()}, {"rendered", assembly.rendered()},
                   {"from_journal", assembly.restored()},
                   {"requeued", served ? served->stats.reissued : 0}}},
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
