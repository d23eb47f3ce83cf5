// The report's charts as inline SVG, written by hand on purpose: the report
// is one self-contained HTML file, SVG is text in it (sharp at any zoom,
// searchable, a few KB), and Debian has no C++ plotting library; gnuplot or
// matplotlib would add a program and a language to the build for two kinds
// of chart.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace bdlc {

struct PlotSeries {
  std::string name, color;
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in x order
};

// A marker on the plot: a reading of a series at equal time or equal error.
struct PlotMark {
  double x = 0, y = 0;
  std::string color;
  bool hollow = false;  // hollow: an extrapolated reading
  bool square = false;  // square: equal error; circle: equal time
};

struct LogLogPlot {
  std::string x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotMark> marks;
  std::optional<double> x_guide, y_guide;  // dashed lines: the equal time and the equal error
};

std::string LogLogSvg(const LogLogPlot& plot, int width, int height);

struct BiasNoiseBar {
  std::string label, color;
  double bias2 = 0, noise = 0;
};

// One horizontal bar per entry. Its length is bias² + noise on a log axis
// (the errors span decades); its dark part is bias²'s share of it.
std::string BiasNoiseSvg(const std::vector<BiasNoiseBar>& bars, int width);

// A horizontal colour scale from `lo` to `hi` (log-spaced labels when `log`).
std::string ColorScaleSvg(double lo, double hi, bool log, const std::string& label, int width);

}  // namespace bdlc
