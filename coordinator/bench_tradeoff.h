// Reading a method's speed-against-error curve: its relMSE at a given time
// (equal time) and the time it needs for a given relMSE (equal quality).
//
// Between measured budgets the curve is a straight line in log–log space.
// Outside them an unbiased method is extrapolated, as relMSE ∝ 1/time (its
// error is all variance, which falls as 1/samples). A biased method's error
// levels off at its bias, so beyond its budgets only a bound is given: with
// more time than its largest budget took, its error is at most that
// budget's; with less than its smallest took, at least that budget's (less
// time is fewer samples: more noise on the same bias); to an error its
// smallest budget beat, it needs at most that budget's time. Below its
// least error nothing is said: its bias may never get there.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace bdlc {

struct TradeoffPoint {
  double seconds = 0, relmse = 0;
};

struct TradeoffReading {
  double value = 0;
  bool extrapolated = false;  // outside the measured budgets, as 1/time (unbiased methods)
  bool at_most = false;       // bounds: the nearest measured budget's value (biased methods)
  bool at_least = false;
};

// `curve` in any order; points with a non-positive value are ignored.
std::optional<TradeoffReading> RelMseAtTime(const std::vector<TradeoffPoint>& curve, double seconds, bool unbiased);
std::optional<TradeoffReading> TimeAtRelMse(const std::vector<TradeoffPoint>& curve, double relmse, bool unbiased);

struct MethodTradeoff {
  std::string method;
  std::vector<TradeoffPoint> points;
  bool unbiased = false;
};

// The report's headline for `scene`: at `seconds` (the largest budget of
// `anchor_method`), the method with the least relMSE and how many times
// less than the next; bounds and extrapolations say so, methods without a
// reading are named, and a least reading that is only a lower bound shows
// no method best.
std::string EqualTimeHeadline(const std::string& scene, const std::string& anchor_method, double seconds,
                              const std::vector<MethodTradeoff>& methods);

}  // namespace bdlc
