// The `bdlc` command line: render, coordinator, compare.
#include <cstdio>

#include <CLI/CLI.hpp>
#include <spdlog/cfg/helpers.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "coordinator/bench_command.h"
#include "coordinator/reference_cache.h"
#include "coordinator/compare_command.h"
#include "coordinator/render_command.h"
#include "coordinator/serve_frame.h"
#include "proto/token_file.h"
#include "renderer/core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"bdlc: bidirectional lightcuts renderer"};
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();

  bdlc::RenderCommandOptions r;
  std::vector<std::string> defines;
  // The options that decide the frame, shared by `render` and `coordinator`.
  auto frame_options = [&](CLI::App* c) {
    c->add_option("scene", r.scene, "Mitsuba XML scene file");
    c->add_option("-c,--config", r.configs, "YAML settings file (repeatable)");
    c->add_option("--set", r.sets, "setting override key=value (repeatable)");
    c->add_option("-D,--define", defines, "scene parameter name=value for $name (repeatable)");
    c->add_option("-o,--output", r.output, "output OpenEXR file")->capture_default_str();
    c->add_option("--method", r.method, "rendering method: bdlc (default), bdlc-kk, vpl, pt, bdpt (render_settings.h)");
    c->add_option("--vpls", r.vpls, "vpl, bdlc: number of VPLs (default 1000000)");
    c->add_option("--eye-paths", r.eye_paths, "vpl, bdlc: eye paths per pixel (default 64)");
    c->add_option("--error", r.error, "vpl, bdlc: lightcut error threshold (default 0.02)");
    c->add_option("--max-cut", r.max_cut, "vpl, bdlc: maximum cut size (default 20000)");
    c->add_option("--res", r.resolution, "image size WIDTHxHEIGHT");
    c->add_option("--spp", r.spp, "samples per pixel");
    c->add_option("--max-depth", r.max_depth, "maximum path depth (-1: unbounded)");
    c->add_option("--seed", r.seed, "frame seed");
    c->add_option("--stats", r.stats_path, "write statistics as JSON to this file");
    c->add_flag("--png", r.png, "also write a tone-mapped PNG preview beside the EXR");
    c->add_option("--cuts", r.cuts_output,
                  "vpl, bdlc: write each pixel's summed cut size (pairs evaluated) to this EXR");
    c->add_flag("--lenient", r.lenient, "warn about and skip unsupported scene elements");
    c->add_option("--journal", r.journal,
                  "append every finished tile to DIR/tiles.journal (fsync'd), to resume from");
    c->add_flag("--resume", r.resume, "continue the render journalled in --journal DIR");
    c->add_option("--preview", r.preview,
                  "while rendering, write the finished tiles to this .exr or .png");
    c->add_option("--preview-seconds", r.preview_seconds, "seconds between two previews")
        ->check(CLI::Range(0.1, 1e6))
        ->capture_default_str();
    c->add_option("--lease-seconds", r.lease_seconds,
                  "with workers: seconds a worker holds a tile without renewing it")
        ->check(CLI::Range(1, 86400))
        ->capture_default_str();
  };
  CLI::App* render = app.add_subcommand("render", "render a scene (default: the built-in one)");
  frame_options(render);
  render->add_option("--threads", r.threads, "render threads (0: all; with --workers: each worker's)");
  render->add_option("--workers", r.workers, "render through N local bdlc-worker processes (0: in-process)")
      ->check(CLI::Range(0, 256));

  std::string token_file;
  CLI::App* coordinator = app.add_subcommand(
      "coordinator", "build a frame's shared data and serve its tiles to bdlc-worker processes");
  frame_options(coordinator);
  coordinator->add_option("--listen", r.listen, "HOST:PORT to serve on (port 0: any free one)")
      ->capture_default_str();
  coordinator->add_option("--token-file", token_file,
                          "file holding the token workers must present (needed off loopback)");
  coordinator->add_option("--tls-cert", r.tls.cert, "serve TLS with this PEM certificate chain");
  coordinator->add_option("--tls-key", r.tls.key, "the PEM private key of --tls-cert");
  coordinator->add_option("--tls-client-ca", r.tls.ca,
                          "mutual TLS: require worker certificates signed by this PEM CA");
  coordinator->add_option("--address-file", r.address_file,
                          "write the HOST:PORT listened on to this file once serving");

  std::vector<std::string> compared;
  bool json = false;
  CLI::App* compare = app.add_subcommand(
      "compare", "error metrics of an image against a reference; of several renders (seeds), "
                 "their mean's and the error split into bias and noise");
  compare->add_option("images", compared, "IMAGE... REFERENCE (.exr or .hdr), the reference last")
      ->required()
      ->expected(2, 1 << 16);
  compare->add_flag("--json", json, "print machine-readable JSON");
  std::string mean_out;
  compare->add_option("--mean", mean_out, "write the images' mean to this EXR (e.g. a reference from halves)");
  std::string mask;
  compare->add_option("--mask", mask, "compare only the pixels where this image's luminance is 0.5 or more");

  bdlc::BenchOptions bench_options;
  CLI::App* bench = app.add_subcommand(
      "bench", "run a declared sweep of renders and record speed against error (bench_command.h)");
  bench->add_option("config", bench_options.config, "the sweep's YAML (configs/bench/)")->required();
  bench->add_option("-o,--output", bench_options.output_dir, "directory of the runs and results")->required();
  bench->add_option("--workers", bench_options.workers, "render each run through N local bdlc-worker processes")
      ->check(CLI::Range(0, 256));
  bench->add_option("--threads", bench_options.threads, "render threads (0: all)");
  bench->add_flag("--dry-run", bench_options.dry_run, "check the sweep and print its size; render nothing");
  bench_options.reference_cache = bdlc::ReferenceCache::DefaultDir();
  bench->add_option("--reference-cache", bench_options.reference_cache,
                    "keep and reuse references here, by build, scene, size, method and samples (\"\": none)")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints help (exit 0) or the error; every usage error is exit 2,
    // whatever CLI11's own code for it.
    return app.exit(e) == 0 ? 0 : 2;
  }
  auto logger = spdlog::stderr_color_mt("bdlc");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("[%T.%e] [%^%l%$] %v");

  try {
    if (*render || *coordinator) {
      for (const std::string& d : defines) {
        size_t eq = d.find('=');
        if (eq == std::string::npos || eq == 0) throw bdlc::UsageError("-D " + d, "expected name=value");
        r.defines[d.substr(0, eq)] = d.substr(eq + 1);
      }
      if (*coordinator) {
        r.serve = true;
        if (!token_file.empty()) r.token = bdlc::ReadTokenFile(token_file);
        if (r.token.empty() && !bdlc::IsLoopbackAddress(r.listen))
          throw bdlc::UsageError("--listen " + r.listen,
                                 "serving beyond loopback needs --token-file: anyone who can "
                                 "reach the port could submit tiles");
      }
      return bdlc::RunRender(r);
    }
    if (*bench) return bdlc::RunBench(bench_options);
    if (*compare) {
      std::string reference = compared.back();
      compared.pop_back();
      return bdlc::RunCompare(compared, reference, json, mean_out, mask);
    }
  } catch (const bdlc::UsageError& e) {
    std::fprintf(stderr, "bdlc: usage error: %s\n", e.what());
    return 2;
  } catch (const bdlc::InputError& e) {
    std::fprintf(stderr, "bdlc: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bdlc: internal error: %s\n", e.what());
    return 70;
  }
  return 0;
}
