#include "bench/svg_plot.h"

#include <gtest/gtest.h>

namespace kittwin::bench {
namespace {

int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(SvgPlot, BarChartHasOneBarPerValueAndWhiskers) {
  const std::string svg = BarChartSvg({{"a", 50, 40, 60}, {"b<c", 100}, {"c", 0}},
                                      {"Title & more", "%", 100.0});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(Count(svg, "<rect"), 4);  // background + 3 bars
  EXPECT_NE(svg.find("Title &amp; more"), std::string::npos);
  EXPECT_NE(svg.find("b&lt;c"), std::string::npos);
  // The full bar reaches the top of the plot area (y = 40) and the half bar the middle.
  EXPECT_NE(svg.find("y=\"40.00\""), std::string::npos);
  EXPECT_EQ(BarChartSvg({{"a", 1}}, {"t", "y"}), BarChartSvg({{"a", 1}}, {"t", "y"}));
}

TEST(SvgPlot, HistogramCountsValuesIntoBins) {
  const std::string svg = HistogramSvg({0.5, 0.6, 1.5, 99}, 0, 4, 4, {"h", ""}, "mm");
  EXPECT_EQ(Count(svg, "<rect"), 5);
  EXPECT_NE(svg.find(">mm</text>"), std::string::npos);
  EXPECT_EQ(Count(svg, "</svg>"), 1);
}

TEST(SvgPlot, AxisTicksAreRoundSteps) {
  // 132 attempts once gave ticks at 26.4, 52.8, 79.2, ...: now 0, 20, ..., 140.
  EXPECT_DOUBLE_EQ(TickStep(132), 20);
  EXPECT_EQ(AxisTicks(132), (std::vector<double>{0, 20, 40, 60, 80, 100, 120, 140}));
  EXPECT_EQ(AxisTicks(100), (std::vector<double>{0, 20, 40, 60, 80, 100}));
  EXPECT_EQ(AxisTicks(7), (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_DOUBLE_EQ(TickStep(3), 0.5);
  EXPECT_DOUBLE_EQ(TickStep(40), 10);
  EXPECT_DOUBLE_EQ(TickStep(300), 50);
  for (double y_max : {0.3, 1.0, 9.0, 26.4, 132.0, 349.0}) {
    const std::vector<double> t = AxisTicks(y_max);
    EXPECT_GE(t.back(), y_max);
    EXPECT_LE(t.size(), 8u);
  }
  const std::string svg = BarChartSvg({{"a", 132}}, {"t", "attempts"});
  EXPECT_NE(svg.find(">140</text>"), std::string::npos);
  EXPECT_NE(svg.find(">60</text>"), std::string::npos);
  EXPECT_EQ(svg.find("26.4"), std::string::npos);
}

TEST(SvgPlot, TheHistogramsLastBinIsLabelledAsTheOverflow) {
  const std::string svg =
      HistogramSvg({0.2, 9.7, 12.0, 40.0}, 0.0, 10.0, 20, {"h", "attempts"}, "mm", "mm");
  EXPECT_NE(svg.find(">\u2265 9.5 mm</text>"), std::string::npos);
  EXPECT_NE(svg.find(">9</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">9.5</text>"), std::string::npos);
  EXPECT_EQ(Count(svg, "<rect"), 21);  // background + 20 bins
}

}  // namespace
}  // namespace kittwin::bench
