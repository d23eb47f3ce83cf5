#include "coordinator/bench_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "coordinator/bench_config.h"
#include "coordinator/bench_report.h"
#include "coordinator/reference_cache.h"
#include "coordinator/render_command.h"
#include "coordinator/sweep_progress.h"
#include "renderer/core/error.h"
#include "renderer/frame/render_settings.h"
#include "renderer/frame/scene_bundle.h"
#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

// A file-name-safe id of a run: scene, method, settings, seed.
std::string RunId(const BenchScene& scene, const BenchPoint& p, uint64_t seed) {
  std::string id = scene.name + "-" + p.method;
  for (const auto& [k, v] : p.settings) id += "-" + k + "=" + v;
  id += "-s" + std::to_string(seed);
  for (char& c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.' && c != '=') c = '_';
  return id;
}

class Sweep {
 public:
  Sweep(const BenchOptions& o, std::vector<PlannedRun> plan) : o_(o), progress_(std::move(plan)) {}

  // The render's stats: from an earlier run of the sweep if it finished,
  // else rendered now.
  nlohmann::json Render(const BenchScene& scene, const std::string& method,
                        const std::vector<std::pair<std::string, std::string>>& settings, uint64_t seed,
                        const fs::path& stem) {
    fs::path exr = stem.string() + ".exr", stats = stem.string() + ".json";
    if (fs::exists(stats) && fs::exists(exr)) {
      nlohmann::json kept = Read(stats);
      progress_.Kept(scene.name, method, kept.value(nlohmann::json::json_pointer("/seconds/total"), 0.0));
      return kept;
    }
    RenderCommandOptions r;
    r.scene = scene.scene;
    if (!scene.res.empty()) r.resolution = scene.res;
    r.method = method;
    for (const auto& [k, v] : settings) r.sets.push_back(k + "=" + v);
    r.seed = seed;
    r.workers = o_.workers;
    if (o_.threads > 0) r.threads = o_.threads;
    r.output = exr.string();
    r.progress = false;  // the sweep's own progress stands for it
    // Where the solver worked, for the report's heat maps.
    if (RenderSettings::UsesVpls(method)) r.cuts_output = stem.string() + ".cuts.exr";
    // Written last, to a temporary name: a stats file means a finished run.
    fs::path part = stats.string() + ".part";
    r.stats_path = part.string();
    progress_.Start(scene.name, method, stem.filename().string());
    auto t0 = std::chrono::steady_clock::now();
    int rc;
    {
      // A render's info lines would bury the sweep's progress; debug shows them.
      QuietLogs quiet;
      rc = RunRender(r);
    }
    if (rc != 0) ThrowInputError(stem.filename().string(), "the render exited with {}", rc);
    fs::rename(part, stats);
    progress_.Done(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return Read(stats);
  }

  size_t rendered() const { return progress_.rendered(); }
  size_t kept() const { return progress_.kept(); }
  void Finish() { progress_.Finish(); }
  void Note(const std::string& text) { progress_.Note(text); }

 private:
  struct QuietLogs {
    spdlog::level::level_enum was = spdlog::get_level();
    QuietLogs() {
      if (was == spdlog::level::info) spdlog::set_level(spdlog::level::warn);
    }
    ~QuietLogs() { spdlog::set_level(was); }
  };
  static nlohmann::json Read(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
  }
  const BenchOptions& o_;
  SweepProgress progress_;
};

struct Reference {
  Image image;
  double noise = 0;  // relMSE of the mean of the halves against the truth, estimated
  std::string path;
  std::string name;  // relative to the sweep's directory
};

Reference FromHalves(const std::vector<Image>& halves, const fs::path& dir, const std::string& base) {
  Reference ref;
  ref.noise = CompareImages(halves[0], halves[1]).rel_mse / 4;
  ref.image = halves[0];
  for (size_t i = 0; i < ref.image.pixels.size(); ++i)
    ref.image.pixels[i] = (halves[0].pixels[i] + halves[1].pixels[i]) * 0.5f;
  ref.path = (dir / (base + ".exr")).string();
  ref.name = dir.filename().string() + "/" + base + ".exr";
  WriteExr(ref.path, ref.image);
  return ref;
}

// Two halves of the declared samples with their own seeds (or the two
// given); their mean is the reference and a quarter of their relMSE to
// each other its noise. Rendered halves come from, and go to, the cache.
Reference MakeReference(Sweep& sweep, const BenchScene& s, const fs::path& dir, const ReferenceCache& cache,
                        bool* from_cache) {
  *from_cache = false;
  if (!s.reference_images.empty()) {
    std::vector<Image> halves;
    for (const std::string& path : s.reference_images) halves.push_back(ReadImage(path));
    if (halves[0].width != halves[1].width || halves[0].height != halves[1].height)
      ThrowInputError(s.reference_images[1], "the reference halves of scene '{}' differ in size", s.name);
    return FromHalves(halves, dir, s.name + "-given");
  }
  int half = (s.reference_spp + 1) / 2;
  std::string base = s.name + "-" + s.reference_method + "-" + std::to_string(2 * half) + "spp";
  std::vector<fs::path> files;
  for (int h : {1, 2})
    for (const char* ext : {".exr", ".json"}) files.push_back(dir / (base + "-half" + std::to_string(h) + ext));
  // The key costs a hash of the executable and of the scene's files: made
  // only when the sweep's own directory lacks the halves.
  bool present = fs::exists(files[0]) && fs::exists(files[1]) && fs::exists(files[2]) && fs::exists(files[3]);
  ReferenceCache::Fields key_fields;
  if (!present && !cache.dir().empty()) {
    key_fields = {{"build", ExecutableDigest()},
                  {"scene", s.scene.empty() ? "builtin" : BundleScene(s.scene).Digest()},
                  {"res", s.res.empty() ? "the scene's" : s.res},
                  {"method", s.reference_method},
                  {"spp_per_half", std::to_string(half)},
                  {"seeds", "1001,1002"}};
    *from_cache = cache.Fetch(ReferenceCache::Key(key_fields), files);
  }
  std::vector<Image> halves;
  for (uint64_t h : {1, 2}) {
    fs::path stem = dir / (base + "-half" + std::to_string(h));
    sweep.Render(s, s.reference_method, {{"spp", std::to_string(half)}}, 1000 + h, stem);
    halves.push_back(ReadExr(stem.string() + ".exr"));
  }
  if (!key_fields.empty() && !*from_cache) cache.Store(key_fields, files);  // rendered just now
  return FromHalves(halves, dir, base);
}

double Mean(const std::vector<nlohmann::json>& runs, const nlohmann::json::json_pointer& p) {
  double sum = 0;
  for (const nlohmann::json& j : runs) sum += j.value(p, 0.0);
  return sum / double(runs.size());
}

void WriteCsv(const fs::path& path, const nlohmann::json& rows) {
  const std::vector<std::string> cols = {
      "scene", "method", "budget_key", "budget_value", "runs", "seconds_total", "seconds_vpl_pass",
      "seconds_tree", "seconds_pixel_pass", "rays", "pairs", "mean_cut", "max_cut", "relmse", "rmse",
      "energy_ratio", "nonfinite_pixels", "bias2", "noise", "reference_noise", "refused"};
  std::ofstream out(path);
  for (size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << "\n";
  for (const nlohmann::json& r : rows) {
    for (size_t i = 0; i < cols.size(); ++i) {
      const nlohmann::json& v = r[cols[i]];
      std::string s = v.is_null() ? "" : v.is_string() ? v.get<std::string>() : v.dump();
      if (s.find_first_of(",\"") != std::string::npos) {
        std::string q;
        for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        s = "\"" + q + "\"";
      }
      out << (i ? "," : "") << s;
    }
    out << "\n";
  }
}

}  // namespace

namespace {

// Every run the sweep takes, in its order (RunBench's loops): the
// references' halves, then every point for seed 1, for seed 2, …, scene by
// scene.
std::vector<PlannedRun> Plan(const BenchConfig& config) {
  auto number = [](const std::vector<std::pair<std::string, std::string>>& settings, const char* key, double def) {
    for (const auto& [k, v] : settings)
      if (k == key) return std::atof(v.c_str());
    return def;
  };
  std::vector<PlannedRun> plan;
  for (const BenchScene& s : config.scenes) {
    if (s.missing) continue;
    int w = 0, h = 0;
    double pixels = std::sscanf(s.res.c_str(), "%dx%d", &w, &h) == 2 ? double(w) * h : 1;
    if (s.reference_images.empty())
      for (int half = 0; half < 2; ++half)
        plan.push_back({s.name, s.reference_method, false, pixels * double((s.reference_spp + 1) / 2)});
    for (int k = 0; k < config.seeds; ++k)
      for (const BenchPoint& p : config.points) {
        bool lightcuts = RenderSettings::UsesVpls(p.method);
        double samples = number(p.settings, lightcuts ? "eye_paths" : "spp", 64);
        plan.push_back({s.name, p.method, lightcuts, pixels * samples});
      }
  }
  return plan;
}

}  // namespace

int RunBench(const BenchOptions& o) {
  BenchConfig config = LoadBenchConfig(o.config);
  fs::path dir = o.output_dir, runs_dir = dir / "runs", refs_dir = dir / "references";
  fs::create_directories(runs_dir);
  fs::create_directories(refs_dir);
  size_t scenes = size_t(std::count_if(config.scenes.begin(), config.scenes.end(),
                                       [](const BenchScene& s) { return !s.missing; }));
  std::vector<PlannedRun> plan = Plan(config);
  size_t total = plan.size();
  if (o.dry_run) {
    fmt::print("{}: {} scenes ({} present), {} points × {} seeds: {} renders with the references\n",
               config.path, config.scenes.size(), scenes, config.points.size(), config.seeds, total);
    return 0;
  }
  Sweep sweep(o, std::move(plan));
  ReferenceCache cache(o.reference_cache);
  nlohmann::json rows = nlohmann::json::array(), refs = nlohmann::json::array();
  nlohmann::json skipped = nlohmann::json::array();
  for (const BenchScene& scene : config.scenes) {
    if (scene.missing) {
      sweep.Note(fmt::format("skipping scene '{}': {} does not exist", scene.name, scene.scene));
      skipped.push_back({{"scene", scene.name}, {"path", scene.scene}, {"reason", "the scene file does not exist"}});
      continue;
    }
    bool cached = false;
    Reference ref = MakeReference(sweep, scene, refs_dir, cache, &cached);
    if (cached) sweep.Note(fmt::format("scene '{}': the reference's halves came from {}", scene.name, cache.dir()));
    refs.push_back({{"scene", scene.name}, {"method", scene.reference_method}, {"from_cache", cached},
                    {"spp", scene.reference_spp}, {"noise", ref.noise}, {"path", ref.path},
                    {"image", ref.name}});
    // Seed by seed, each round rendering every point once: the machine's
    // speed drifts (1.5× within an hour, measured here), and this way the
    // drift falls on every method alike, not on whichever comes last.
    std::vector<std::vector<nlohmann::json>> point_stats(config.points.size());
    for (int k = 1; k <= config.seeds; ++k)
      for (size_t i = 0; i < config.points.size(); ++i) {
        const BenchPoint& p = config.points[i];
        fs::path stem = runs_dir / RunId(scene, p, uint64_t(k));
        point_stats[i].push_back(sweep.Render(scene, p.method, p.settings, uint64_t(k), stem));
      }
    for (size_t i = 0; i < config.points.size(); ++i) {
      const BenchPoint& p = config.points[i];
      const std::vector<nlohmann::json>& stats = point_stats[i];
      std::vector<Image> images;
      for (int k = 1; k <= config.seeds; ++k)
        images.push_back(ReadExr((runs_dir / RunId(scene, p, uint64_t(k))).string() + ".exr"));
      double relmse = 0, rmse = 0, energy = 0;
      uint64_t nonfinite = 0, max_cut = 0;
      for (const Image& img : images) {
        ImageMetrics m = CompareImages(img, ref.image);
        relmse += m.rel_mse / double(images.size());
        rmse += m.rmse / double(images.size());
        energy += m.energy_ratio / double(images.size());
        nonfinite += m.nonfinite_pixels;
      }
      for (const nlohmann::json& j : stats) max_cut = std::max(max_cut, j["cut_size"].value("max", uint64_t(0)));
      nlohmann::json settings = nlohmann::json::object();
      for (const auto& [k, v] : p.settings) settings[k] = v;
      using P = nlohmann::json::json_pointer;
      nlohmann::json row = {
          {"scene", scene.name},
          {"method", p.method},
          {"settings", settings},
          {"budget_key", p.budget_key},
          {"budget_value", p.budget_value},
          {"runs", images.size()},
          {"seconds_total", Mean(stats, P("/seconds/total"))},
          {"seconds_vpl_pass", Mean(stats, P("/seconds/vpl_pass"))},
          {"seconds_tree", Mean(stats, P("/seconds/tree_build"))},
          {"seconds_pixel_pass", Mean(stats, P("/seconds/pixel_pass"))},
          {"rays", Mean(stats, P("/rays"))},
          {"pairs", Mean(stats, P("/pairs_evaluated"))},
          {"mean_cut", Mean(stats, P("/cut_size/mean"))},
          {"max_cut", max_cut},
          {"nonfinite_pixels", nonfinite},
          {"reference_noise", ref.noise},
          {"relmse", relmse},
          {"rmse", rmse},
          {"energy_ratio", energy},
          {"bias2", nullptr},
          {"noise", nullptr},
          {"refused", nullptr},
          // Seed 1's render and cut sizes, relative to DIR: the report's close-ups.
          {"image", "runs/" + RunId(scene, p, 1) + ".exr"},
          {"cuts", RenderSettings::UsesVpls(p.method) ? nlohmann::json("runs/" + RunId(scene, p, 1) + ".cuts.exr")
                                                      : nlohmann::json(nullptr)}};
      if (images.size() >= 2) {
        BiasNoise bn = SplitBiasNoise(images, ref.image);
        row["bias2"] = bn.bias2;
        row["noise"] = bn.noise;
      }
      if (ref.noise > relmse / 10) {
        // No misleading number: the reference cannot resolve this error.
        row["refused"] = fmt::format(
            "the reference's own noise {:.3g} is above 1/10 of the relMSE {:.3g} it would measure: "
            "give scene '{}' a reference of more samples",
            ref.noise, relmse, scene.name);
        for (const char* k : {"relmse", "rmse", "bias2", "noise"}) row[k] = nullptr;
      }
      rows.push_back(row);
    }
  }
  nlohmann::json results = {
      {"config", config.path},
      {"machine", {{"cores", std::thread::hardware_concurrency()}, {"cpu", CpuModel()}}},
      {"build", {{"version", BDLC_VERSION}, {"type", BDLC_BUILD_TYPE}}},
      {"seeds", config.seeds},
      {"references", refs},
      {"skipped", skipped},
      {"rows", rows}};
  std::ofstream(dir / "results.json") << results.dump(1) << "\n";
  WriteCsv(dir / "results.csv", rows);
  sweep.Finish();
  std::vector<std::string> headlines = WriteBenchReport(dir.string(), config);
  fmt::print(stderr, "bench: {} runs rendered, {} kept from before; {} rows in {}, the report in {}\n",
             sweep.rendered(), sweep.kept(), rows.size(), (dir / "results.json").string(),
             (dir / "report.html").string());
  for (const std::string& h : headlines) fmt::print(stderr, "bench: {}\n", h);
  return 0;
}

}  // namespace bdlc
