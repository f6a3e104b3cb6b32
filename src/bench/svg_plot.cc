#include "bench/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace kittwin::bench {

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

std::string Label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

}  // namespace

double TickStep(double y_max) {
  if (!(y_max > 0)) return 1;
  const double raw = y_max / 7.0;  // at most 7 intervals
  double step = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * step >= raw * (1 - 1e-9)) return m * step;
  }
  return 10 * step;
}

std::vector<double> AxisTicks(double y_max) {
  const double step = TickStep(y_max);
  const int n = std::max(1, static_cast<int>(std::ceil(y_max / step - 1e-9)));
  std::vector<double> ticks;
  for (int i = 0; i <= n; ++i) ticks.push_back(step * i);
  return ticks;
}

namespace {

// Frame, title, y axis with ticks at AxisTicks(y_max). Returns the plot area through the
// out-parameters and the axis top (the last tick) as the value drawn at the top of the area.
double Frame(std::ostringstream& s, const ChartStyle& st, double y_max, double& x0, double& y0,
             double& w, double& h) {
  x0 = 60;
  y0 = 40;
  w = st.width - 80.0;
  h = st.height - 110.0;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << st.width << "\" height=\""
    << st.height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << st.width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
    << XmlEscape(st.title) << "</text>\n";
  const std::vector<double> ticks = AxisTicks(y_max);
  const double top = ticks.back();
  for (double v : ticks) {
    const double y = y0 + h - h * v / top;
    s << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(y) << "\" x2=\"" << Num(x0 + w)
      << "\" y2=\"" << Num(y) << "\" stroke=\"#ddd\"/>\n"
      << "<text x=\"" << Num(x0 - 6) << "\" y=\"" << Num(y + 4) << "\" text-anchor=\"end\">"
      << Label(v) << "</text>\n";
  }
  s << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(y0) << "\" x2=\"" << Num(x0) << "\" y2=\""
    << Num(y0 + h) << "\" stroke=\"black\"/>\n"
    << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(y0 + h) << "\" x2=\"" << Num(x0 + w)
    << "\" y2=\"" << Num(y0 + h) << "\" stroke=\"black\"/>\n"
    << "<text x=\"16\" y=\"" << Num(y0 + h / 2) << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 "
    << Num(y0 + h / 2) << ")\">" << XmlEscape(st.y_label) << "</text>\n";
  return top;
}

}  // namespace

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string BarChartSvg(const std::vector<Bar>& bars, const ChartStyle& st) {
  double y_max = st.y_max;
  if (y_max <= 0) {
    y_max = 0;
    for (const auto& b : bars) y_max = std::max({y_max, b.value, b.hi});
    if (y_max <= 0) y_max = 1;
  }
  std::ostringstream s;
  double x0, y0, w, h;
  y_max = Frame(s, st, y_max, x0, y0, w, h);
  const double slot = bars.empty() ? w : w / bars.size();
  auto Y = [&](double v) { return y0 + h - h * std::clamp(v / y_max, 0.0, 1.0); };
  for (size_t i = 0; i < bars.size(); ++i) {
    const Bar& b = bars[i];
    const double bx = x0 + slot * i + slot * 0.15;
    const double bw = slot * 0.7;
    s << "<rect x=\"" << Num(bx) << "\" y=\"" << Num(Y(b.value)) << "\" width=\"" << Num(bw)
      << "\" height=\"" << Num(y0 + h - Y(b.value)) << "\" fill=\"#4a7ebb\"/>\n";
    if (b.lo >= 0) {
      const double cx = bx + bw / 2;
      s << "<line x1=\"" << Num(cx) << "\" y1=\"" << Num(Y(b.lo)) << "\" x2=\"" << Num(cx)
        << "\" y2=\"" << Num(Y(b.hi)) << "\" stroke=\"black\"/>\n";
      for (double v : {b.lo, b.hi}) {
        s << "<line x1=\"" << Num(cx - 5) << "\" y1=\"" << Num(Y(v)) << "\" x2=\"" << Num(cx + 5)
          << "\" y2=\"" << Num(Y(v)) << "\" stroke=\"black\"/>\n";
      }
    }
    const double lx = bx + bw / 2, ly = y0 + h + 14;
    s << "<text x=\"" << Num(lx) << "\" y=\"" << Num(ly) << "\" text-anchor=\"end\" transform=\"rotate(-35 "
      << Num(lx) << " " << Num(ly) << ")\">" << XmlEscape(b.label) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string HistogramSvg(const std::vector<double>& values, double lo, double hi, int bins,
                         const ChartStyle& st, const std::string& x_label,
                         const std::string& unit) {
  bins = std::max(1, bins);
  std::vector<int> counts(bins, 0);
  for (double v : values) {
    int k = static_cast<int>(std::floor((v - lo) / (hi - lo) * bins));
    counts[std::clamp(k, 0, bins - 1)]++;
  }
  std::vector<Bar> bars;
  for (int k = 0; k < bins; ++k) {
    std::string label = Label(lo + (hi - lo) * k / bins);
    if (k == bins - 1) label = "\u2265 " + label + (unit.empty() ? "" : " " + unit);
    bars.push_back({label, static_cast<double>(counts[k])});
  }
  ChartStyle s2 = st;
  if (s2.y_label.empty()) s2.y_label = "count";
  std::string svg = BarChartSvg(bars, s2);
  const std::string caption = "<text x=\"" + std::to_string(st.width / 2) + "\" y=\"" +
                              std::to_string(st.height - 8) + "\" text-anchor=\"middle\">" +
                              XmlEscape(x_label) + "</text>\n</svg>\n";
  svg.replace(svg.rfind("</svg>\n"), 7, caption);
  return svg;
}

}  // namespace kittwin::bench
