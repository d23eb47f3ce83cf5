// Reading a method's speed-against-error curve: its relMSE at a given time
// (equal time) and the time it needs for a given relMSE (equal quality).
//
// Between measured budgets the curve is a straight line in log–log space.
// Outside them an unbiased method is extrapolated, as relMSE ∝ 1/time (its
// error is all variance, which falls as 1/samples). A biased method's error
// levels off at its bias, so beyond its budgets only a bound is given: with
// more time than its largest budget took, its error is at most that
// budget's; to an error its smallest budget beat, it needs at most that
// budget's time. Short of its smallest budget, or below its least error,
// nothing is said.
#pragma once

#include <optional>
#include <vector>

namespace bdlc {

struct TradeoffPoint {
  double seconds = 0, relmse = 0;
};

struct TradeoffReading {
  double value = 0;
  bool extrapolated = false;  // outside the measured budgets, as 1/time (unbiased methods)
  bool at_most = false;       // a bound: the nearest measured budget's value (biased methods)
};

// `curve` in any order; points with a non-positive value are ignored.
std::optional<TradeoffReading> RelMseAtTime(const std::vector<TradeoffPoint>& curve, double seconds, bool unbiased);
std::optional<TradeoffReading> TimeAtRelMse(const std::vector<TradeoffPoint>& curve, double relmse, bool unbiased);

}  // namespace bdlc
