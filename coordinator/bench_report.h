// DIR/report.html: a `bdlc bench` sweep read by a person. One self-contained
// file (no network: plots are inline SVG, images inline PNG), per scene:
//   - the headline: which method has the least error at equal time, by how much;
//   - seconds against relMSE, log–log, a line per method, the equal-time and
//     equal-error readings marked (bench_tradeoff.h);
//   - bias² and noise as stacked bars;
//   - the paper-style timing table (VPL pass, vpl and bdlc pixel passes and
//     their ratio, bdpt and pt at equal time and at equal quality);
//   - close-ups of the reference and every method with false-colour error,
//     of the regions the config names or else the worst one;
//   - each lightcut method's cut size per pixel: where the solver worked.
#pragma once

#include <string>
#include <vector>

#include "coordinator/bench_config.h"

namespace bdlc {

// Reads DIR/results.json and the images it names; writes DIR/report.html.
// Returns each scene's headline sentence.
std::vector<std::string> WriteBenchReport(const std::string& dir, const BenchConfig& config);

}  // namespace bdlc
