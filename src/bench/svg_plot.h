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

/// A vertical bar chart.
std::string BarChartSvg(const std::vector<Bar>& bars, const ChartStyle& style);

/// A histogram of `values` in `bins` equal bins over [lo, hi] (values outside go to the end bins).
std::string HistogramSvg(const std::vector<double>& values, double lo, double hi, int bins,
                         const ChartStyle& style, const std::string& x_label);

/// Escapes &, <, >, " for SVG/XML text.
std::string XmlEscape(const std::string& s);

}  // namespace kittwin::bench
