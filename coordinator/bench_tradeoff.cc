#include "coordinator/bench_tradeoff.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace bdlc {
namespace {

struct LogPoint {
  double x, y;  // log(seconds), log(relmse)
};

std::vector<LogPoint> ToLog(const std::vector<TradeoffPoint>& curve) {
  std::vector<LogPoint> p;
  for (const TradeoffPoint& c : curve)
    if (c.seconds > 0 && c.relmse > 0 && std::isfinite(c.seconds) && std::isfinite(c.relmse))
      p.push_back({std::log(c.seconds), std::log(c.relmse)});
  std::sort(p.begin(), p.end(), [](const LogPoint& a, const LogPoint& b) { return a.x < b.x; });
  return p;
}

// y at x on the polyline through `p` (sorted by x, y falling). Outside it,
// slope −1 from the nearest end when `extrapolate`; else past the end the
// end's y as an upper bound, and before the start the start's y as a lower
// bound if `floor_before_start`, else nothing.
std::optional<TradeoffReading> YAt(const std::vector<LogPoint>& p, double x, bool extrapolate,
                                   bool floor_before_start) {
  if (p.empty()) return std::nullopt;
  if (x < p.front().x || x > p.back().x) {
    if (!extrapolate) {
      if (x > p.back().x) return TradeoffReading{std::exp(p.back().y), false, true, false};
      if (!floor_before_start) return std::nullopt;
      return TradeoffReading{std::exp(p.front().y), false, false, true};
    }
    const LogPoint& end = x < p.front().x ? p.front() : p.back();
    return TradeoffReading{std::exp(end.y - (x - end.x)), true, false};
  }
  for (size_t i = 1; i < p.size(); ++i)
    if (x <= p[i].x) {
      double span = p[i].x - p[i - 1].x;
      double t = span > 0 ? (x - p[i - 1].x) / span : 0;
      return TradeoffReading{std::exp(p[i - 1].y + t * (p[i].y - p[i - 1].y)), false, false};
    }
  return TradeoffReading{std::exp(p.front().y), false, false};  // a single point at x
}

}  // namespace

std::optional<TradeoffReading> RelMseAtTime(const std::vector<TradeoffPoint>& curve, double seconds, bool unbiased) {
  if (!(seconds > 0)) return std::nullopt;
  return YAt(ToLog(curve), std::log(seconds), unbiased, true);
}

std::optional<TradeoffReading> TimeAtRelMse(const std::vector<TradeoffPoint>& curve, double relmse, bool unbiased) {
  if (!(relmse > 0)) return std::nullopt;
  // The curve with the axes swapped, over the budgets no faster one beat:
  // a budget that took longer for more error (noise) says nothing about
  // the time an error needs, and would make the swapped curve fold back.
  std::vector<LogPoint> p = ToLog(curve), front;
  for (const LogPoint& q : p)
    if (front.empty() || q.y < front.back().y) front.push_back(q);
  for (LogPoint& q : front) std::swap(q.x, q.y);
  std::reverse(front.begin(), front.end());  // by error, ascending
  return YAt(front, std::log(relmse), unbiased, false);
}

std::string EqualTimeHeadline(const std::string& scene, const std::string& anchor_method, double seconds,
                              const std::vector<MethodTradeoff>& methods) {
  struct At {
    double value;
    std::string method, kind;  // kind: what the reading is, when not a measurement
    bool at_least;
  };
  std::vector<At> at;
  std::string unread;
  for (const MethodTradeoff& m : methods) {
    auto r = RelMseAtTime(m.points, seconds, m.unbiased);
    if (!r) {
      unread += (unread.empty() ? "" : ", ") + m.method;
      continue;
    }
    at.push_back({r->value, m.method,
                  r->extrapolated ? " (extrapolated)"
                  : r->at_most    ? " (at most: its largest budget is faster)"
                  : r->at_least   ? " (at least: its smallest budget is slower)"
                                  : "",
                  r->at_least});
  }
  std::stable_sort(at.begin(), at.end(), [](const At& a, const At& b) { return a.value < b.value; });
  std::string left_out = unread.empty() ? "" : "; no reading at that time for " + unread;
  if (at.size() < 2)
    return fmt::format("{}: at {:.1f} s only {} has a reading{}", scene, seconds,
                       at.empty() ? "no method" : at[0].method + at[0].kind, left_out);
  std::string when = fmt::format("{}: at equal time ({:.1f} s, {}'s largest budget)", scene, seconds, anchor_method);
  if (at[0].at_least)
    return fmt::format("{}, no method is shown to have the least relMSE: {}'s is at least {:.3g} (its smallest "
                       "budget is slower), under the next, {}{} ({:.3g}){}",
                       when, at[0].method, at[0].value, at[1].method, at[1].kind, at[1].value, left_out);
  return fmt::format("{}, {}{} has the least relMSE, {:.3g}: {:.2f}× less than the next, {}{} ({:.3g}){}", when,
                     at[0].method, at[0].kind, at[0].value, at[1].value / at[0].value, at[1].method, at[1].kind,
                     at[1].value, left_out);
}

}  // namespace bdlc
