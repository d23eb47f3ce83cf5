// `bdlc bench CONFIG.yaml -o DIR`: runs a declared sweep (bench_config.h)
// as ordinary renders and records, per scene, method and budget, the speed
// against the error to the scene's reference, with bias and noise apart.
//
// DIR/runs/ holds each render (EXR and stats JSON) and DIR/references/ each
// reference's two halves and their mean. A run whose stats exist is kept,
// not rendered again: an interrupted sweep resumes where it stopped. A
// rendered reference is also kept in the reference cache, for later sweeps.
// DIR/results.json and DIR/results.csv are rewritten from the runs at the
// end. A row whose reference is too noisy for it (its noise above 1/10 of
// the row's relMSE) is refused: its error fields are empty and `refused`
// says why. A scene whose file is missing is skipped and listed as such.
#pragma once

#include <string>

namespace bdlc {

struct BenchOptions {
  std::string config;
  std::string output_dir;
  int workers = 0;  // > 0: each render through that many local bdlc-worker processes
  int threads = 0;
  bool dry_run = false;  // check the config and print the plan; render nothing
  std::string reference_cache;  // references kept across sweeps (reference_cache.h); empty: none
};

int RunBench(const BenchOptions& options);

}  // namespace bdlc
