#include "coordinator/bench_tradeoff.h"

#include <algorithm>
#include <cmath>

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
// end's y as a bound, and before the start nothing.
std::optional<TradeoffReading> YAt(const std::vector<LogPoint>& p, double x, bool extrapolate) {
  if (p.empty()) return std::nullopt;
  if (x < p.front().x || x > p.back().x) {
    if (!extrapolate) {
      if (x < p.front().x) return std::nullopt;
      return TradeoffReading{std::exp(p.back().y), false, true};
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
  return YAt(ToLog(curve), std::log(seconds), unbiased);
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
  return YAt(front, std::log(relmse), unbiased);
}

}  // namespace bdlc
