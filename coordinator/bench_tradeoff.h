// Reading a method's speed-against-error curve: its relMSE at a given time
// (equal time) and the time it needs for a given relMSE (equal quality).
//
// Between measured budgets the curve is a straight line in log–log space.
// Outside them only an unbiased method is extrapolated, as relMSE ∝ 1/time
// (its error is all variance, which falls as 1/samples); a biased method's
// error levels off at its bias, so nothing is said beyond what was measured.
#pragma once

#include <optional>
#include <vector>

namespace bdlc {

struct TradeoffPoint {
  double seconds = 0, relmse = 0;
};

struct TradeoffReading {
  double value = 0;
  bool extrapolated = false;  // outside the measured budgets (unbiased methods only)
};

// `curve` in any order; points with a non-positive value are ignored.
std::optional<TradeoffReading> RelMseAtTime(const std::vector<TradeoffPoint>& curve, double seconds, bool unbiased);
std::optional<TradeoffReading> TimeAtRelMse(const std::vector<TradeoffPoint>& curve, double relmse, bool unbiased);

}  // namespace bdlc
