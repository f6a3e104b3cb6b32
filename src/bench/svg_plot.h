// A small SVG writer for the report's plots: bar charts (with optional interval whiskers) and
// histograms. Output is plain SVG 1.1 text, deterministic for the same input (fixed number format).
#pragma once

#include <string>
#include <vector>

namespace kittwin::bench {

struct Bar {
  std::string label;
  double value = 0;
  double lo = -1, hi = -1;  // whisker (same units as value); lo < 0 = none
};

struct ChartStyle {
  std::string title;
  std::string y_label;
  double y_max = -1;  // < 0: from the data
  int width = 640, height = 360;
};

/// The y axis's ticks for data up to y_max (> 0): 0, step, 2 step, ... up to the first tick at
/// or above y_max, the step the smallest of the 1-2-5 series (..., 0.5, 1, 2, 5, 10, ...) that
/// needs at most 7 intervals. The last tick is the top of the plot area.
double TickStep(double y_max);
std::vector<double> AxisTicks(double y_max);

/// A vertical bar chart.
std::string BarChartSvg(const std::vector<Bar>& bars, const ChartStyle& style);

/// A histogram of `values` in `bins` equal bins over [lo, hi]; values outside go to the end
/// bins, so the last bin is labelled as the overflow it is ("≥ 9.5 mm": its lower edge and
/// `unit`), the others by their lower edge.
std::string HistogramSvg(const std::vector<double>& values, double lo, double hi, int bins,
                         const ChartStyle& style, const std::string& x_label,
                         const std::string& unit = "");

/// Escapes &, <, >, " for SVG/XML text.
std::string XmlEscape(const std::string& s);

}  // namespace kittwin::bench
