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

}  // namespace
}  // namespace kittwin::bench
