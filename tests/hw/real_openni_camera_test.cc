// OpenniCamera without a device: every failure is a clear RuntimeFailure, never a crash.
#include <gtest/gtest.h>

#include "common/error.h"
#include "hw/real/openni_camera.h"

namespace kittwin::hw::real {
namespace {

TEST(OpenniCameraTest, NoDeviceGivesAClearError) {
  OpenniConfig c;
  c.device = "any";
  OpenniCamera cam(c);
  try {
    cam.Open();
    GTEST_SKIP() << "an OpenNI2 device is attached; this test expects none";
  } catch (const RuntimeFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("camera 'any'"), std::string::npos) << m;
  }
  EXPECT_FALSE(cam.is_open());
  EXPECT_THROW(cam.Capture(), RuntimeFailure);
  EXPECT_THROW(cam.Intrinsics(), RuntimeFailure);
}

TEST(OpenniCameraTest, MissingOniFileGivesAClearError) {
  OpenniConfig c;
  c.device = "/nonexistent/recording.oni";
  OpenniCamera cam(c);
  try {
    cam.Open();
    FAIL();
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/recording.oni"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(cam.is_open());
}

}  // namespace
}  // namespace kittwin::hw::real
