#include "common/params.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace kittwin {
namespace {

TEST(ParamSetTest, TypedReadsWithDefaults) {
  ParamSet p("scene.yaml: vision");
  p.Set("near_cut_m", "0.55");
  p.Set("mode", "global");
  p.Set("debug", "true");
  p.Set("iterations", "20");
  EXPECT_DOUBLE_EQ(p.Double("near_cut_m", 0.5, 0.0, 2.0), 0.55);
  EXPECT_DOUBLE_EQ(p.Double("absent", 1.25, 0.0, 2.0), 1.25);
  EXPECT_EQ(p.Choice("mode", "paper", {"paper", "global"}), "global");
  EXPECT_TRUE(p.Bool("debug", false));
  EXPECT_EQ(p.Int("iterations", 5, 1, 100), 20);
  EXPECT_NO_THROW(p.RejectUnknown());
}

TEST(ParamSetTest, BadValuesNameFileKeyAndValue) {
  ParamSet p("scene.yaml: vision");
  p.Set("near_cut_m", "abc", "line 7");
  try {
    p.Double("near_cut_m", 0.5, 0.0, 2.0);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scene.yaml"), std::string::npos);
    EXPECT_NE(m.find("near_cut_m"), std::string::npos);
    EXPECT_NE(m.find("abc"), std::string::npos);
    EXPECT_NE(m.find("line 7"), std::string::npos);
  }
  p.Set("near_cut_m", "5");
  EXPECT_THROW(p.Double("near_cut_m", 0.5, 0.0, 2.0), InputError);
  p.Set("mode", "fancy");
  EXPECT_THROW(p.Choice("mode", "paper", {"paper", "global"}), InputError);
}

TEST(ParamSetTest, UnknownKeysAreRejected) {
  ParamSet p("scene.yaml: strategy");
  p.Set("grasp_force", "100");
  p.Set("grasp_froce", "100");
  p.Int("grasp_force", 50, 0, 255);
  try {
    p.RejectUnknown();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grasp_froce"), std::string::npos);
  }
}

}  // namespace
}  // namespace kittwin
