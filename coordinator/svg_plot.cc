#include "coordinator/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "coordinator/xml_escape.h"
#include "renderer/image/false_color.h"

namespace bdlc {
namespace {

std::string Number(double v) {
  double a = std::abs(v);
  if (a != 0 && (a < 1e-2 || a >= 1e4)) return fmt::format("{:.0e}", v);
  return fmt::format("{:.3g}", v);
}

// A log axis over whole decades that holds [lo, hi].
struct LogAxis {
  double lo, hi;  // log10 of the ends
  LogAxis(double min, double max) {
    if (!(min > 0) || !(max > 0)) min = max = 1;
    lo = std::floor(std::log10(min));
    hi = std::ceil(std::log10(max));
    if (hi - lo < 1) hi = lo + 1;
  }
  double At(double v, double a, double b) const { return a + (std::log10(v) - lo) / (hi - lo) * (b - a); }
  // Tick values: every decade, and 2 and 5 between when there are few.
  std::vector<std::pair<double, bool>> Ticks() const {
    std::vector<std::pair<double, bool>> t;  // (value, labelled)
    for (int e = int(lo); e <= int(hi); ++e) {
      double d = std::pow(10.0, e);
      t.push_back({d, true});
      if (e < int(hi))
        for (int m = 2; m <= 9; ++m) t.push_back({m * d, hi - lo <= 2 && (m == 2 || m == 5)});
    }
    return t;
  }
};

void Extend(double v, double* lo, double* hi) {
  if (v > 0 && std::isfinite(v)) *lo = std::min(*lo, v), *hi = std::max(*hi, v);
}

}  // namespace

std::string LogLogSvg(const LogLogPlot& plot, int width, int height) {
  const double left = 70, right = width - 150, top = 15, bottom = height - 45;
  double x0 = std::numeric_limits<double>::max(), x1 = 0, y0 = x0, y1 = 0;
  for (const PlotSeries& s : plot.series)
    for (auto [x, y] : s.points) Extend(x, &x0, &x1), Extend(y, &y0, &y1);
  for (const PlotMark& m : plot.marks) Extend(m.x, &x0, &x1), Extend(m.y, &y0, &y1);
  if (plot.x_guide) Extend(*plot.x_guide, &x0, &x1);
  if (plot.y_guide) Extend(*plot.y_guide, &y0, &y1);
  LogAxis ax(x0, x1), ay(y0, y1);
  auto X = [&](double v) { return ax.At(v, left, right); };
  auto Y = [&](double v) { return ay.At(v, bottom, top); };

  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"{}\" height=\"{}\" "
      "viewBox=\"0 0 {} {}\" font-family=\"sans-serif\" font-size=\"11\">\n",
      width, height, width, height);
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#fff\" stroke=\"#999\"/>\n", left,
                   top, right - left, bottom - top);
  for (auto [v, labelled] : ax.Ticks()) {
    double x = X(v);
    s += fmt::format("<line x1=\"{:.1f}\" y1=\"{}\" x2=\"{:.1f}\" y2=\"{}\" stroke=\"{}\"/>\n", x, top, x, bottom,
                     labelled ? "#ddd" : "#f0f0f0");
    if (labelled)
      s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", x, bottom + 14, Number(v));
  }
  for (auto [v, labelled] : ay.Ticks()) {
    double y = Y(v);
    s += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"{}\"/>\n", left, y, right, y,
                     labelled ? "#ddd" : "#f0f0f0");
    if (labelled)
      s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\" dominant-baseline=\"middle\">{}</text>\n",
                       left - 5, y, Number(v));
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (left + right) / 2, height - 8,
                   XmlEscape(plot.x_label));
  s += fmt::format("<text transform=\"translate(14 {}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                   (top + bottom) / 2, XmlEscape(plot.y_label));
  if (plot.x_guide)
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#555\" "
                     "stroke-dasharray=\"4 3\"/>\n",
                     X(*plot.x_guide), top, bottom);
  if (plot.y_guide)
    s += fmt::format("<line x1=\"{1}\" y1=\"{0:.1f}\" x2=\"{2}\" y2=\"{0:.1f}\" stroke=\"#555\" "
                     "stroke-dasharray=\"4 3\"/>\n",
                     Y(*plot.y_guide), left, right);
  double legend_y = top + 8;
  for (const PlotSeries& series : plot.series) {
    std::vector<std::pair<double, double>> p;
    for (auto [x, y] : series.points)
      if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)) p.push_back({x, y});
    std::sort(p.begin(), p.end());
    std::string line;
    for (auto [x, y] : p) line += fmt::format("{:.1f},{:.1f} ", X(x), Y(y));
    s += fmt::format("<polyline class=\"series\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                     line, series.color);
    for (auto [x, y] : p)
      s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>\n", X(x), Y(y), series.color);
    s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"4\" fill=\"{}\"/>"
                     "<text x=\"{}\" y=\"{}\" dominant-baseline=\"middle\">{}</text>\n",
                     right + 12, legend_y - 2, series.color, right + 32, legend_y, XmlEscape(series.name));
    legend_y += 16;
  }
  for (const PlotMark& m : plot.marks) {
    if (!(m.x > 0 && m.y > 0)) continue;
    std::string fill = m.hollow ? "#fff" : m.color;
    if (m.square)
      s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"9\" height=\"9\" fill=\"{}\" stroke=\"{}\" "
                       "stroke-width=\"1.5\"/>\n",
                       X(m.x) - 4.5, Y(m.y) - 4.5, fill, m.color);
    else
      s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"{}\" stroke=\"{}\" "
                       "stroke-width=\"1.5\"/>\n",
                       X(m.x), Y(m.y), fill, m.color);
  }
  s += "</svg>\n";
  return s;
}

std::string BiasNoiseSvg(const std::vector<BiasNoiseBar>& bars, int width) {
  const double left = 170, right = width - 20, row = 20, top = 8;
  double lo = std::numeric_limits<double>::max(), hi = 0;
  for (const BiasNoiseBar& b : bars) Extend(b.bias2 + b.noise, &lo, &hi);
  LogAxis ax(lo, hi);
  // Bars start at the axis' low end, one decade below the smallest error at least.
  ax.lo = std::min(ax.lo, std::floor(std::log10(lo)) - 1);
  int height = int(top + row * double(bars.size()) + 40);
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"bars\" width=\"{}\" height=\"{}\" "
      "viewBox=\"0 0 {} {}\" font-family=\"sans-serif\" font-size=\"11\">\n",
      width, height, width, height);
  double bottom = top + row * double(bars.size());
  for (auto [v, labelled] : ax.Ticks()) {
    if (!labelled) continue;
    double x = ax.At(v, left, right);
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
                     x, top, bottom, bottom + 14, Number(v));
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">relMSE (log scale); dark: bias², light: "
                   "noise, as shares of it</text>\n",
                   (left + right) / 2, bottom + 32);
  double y = top;
  for (const BiasNoiseBar& b : bars) {
    double total = b.bias2 + b.noise;
    s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\" dominant-baseline=\"middle\">{}</text>\n",
                     left - 6, y + row / 2, XmlEscape(b.label));
    if (total > 0) {
      double end = ax.At(total, left, right), dark = left + (end - left) * std::max(b.bias2, 0.0) / total;
      s += fmt::format("<rect class=\"bias\" x=\"{}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{}\" fill=\"{}\"/>"
                       "<rect class=\"noise\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{}\" "
                       "fill=\"{}\" fill-opacity=\"0.4\"/>\n",
                       left, y + 3, dark - left, row - 6, b.color, dark, y + 3, end - dark, row - 6, b.color);
    }
    y += row;
  }
  s += "</svg>\n";
  return s;
}

std::string ColorScaleSvg(double lo, double hi, bool log, const std::string& label, int width) {
  const int steps = 64, bar_w = width - 20;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"scale\" width=\"{}\" height=\"38\" "
      "font-family=\"sans-serif\" font-size=\"10\">\n",
      width);
  for (int i = 0; i < steps; ++i) {
    Rgb8 c = Viridis((i + 0.5) / steps);
    s += fmt::format("<rect x=\"{:.1f}\" y=\"2\" width=\"{:.1f}\" height=\"10\" fill=\"rgb({},{},{})\"/>", 10.0 + double(bar_w) * i / steps,
                     double(bar_w) / steps + 0.5, c[0], c[1], c[2]);
  }
  double mid = log ? std::sqrt(lo * hi) : (lo + hi) / 2;
  s += fmt::format("\n<text x=\"10\" y=\"24\">{}</text><text x=\"{}\" y=\"24\" text-anchor=\"middle\">{}</text>"
                   "<text x=\"{}\" y=\"24\" text-anchor=\"end\">{}</text>"
                   "<text x=\"{}\" y=\"36\" text-anchor=\"middle\">{}</text>\n</svg>\n",
                   Number(lo), 10 + bar_w / 2, Number(mid), 10 + bar_w, Number(hi), 10 + bar_w / 2, XmlEscape(label));
  return s;
}

}  // namespace bdlc
