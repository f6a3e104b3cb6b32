// TrueCameraMount: exactly the nominal mount when errors.hand_eye is off (every earlier result
// stays the same), a seeded draw of millimetres and tenths of degrees when on.
#include "sim/cell_errors.h"

#include <gtest/gtest.h>

namespace kittwin::sim {
namespace {

TEST(CellErrors, DisabledHandEyeIsTheNominalMountExactly) {
  scene::Scene s;
  s.camera.X_FC = PoseFromXyzRpy(0, 0.095, 0.035, 0, 0, 0);
  s.errors.hand_eye = {false, 0.002, 0.01};
  EXPECT_TRUE(TrueCameraMount(s, 1).matrix() == s.camera.X_FC.matrix());
}

TEST(CellErrors, EnabledHandEyeIsSeededAndOfTheGivenSize) {
  scene::Scene s;
  s.camera.X_FC = PoseFromXyzRpy(0, 0.095, 0.035, 0, 0, 0);
  s.errors.hand_eye = {true, 0.002, 0.5 * M_PI / 180};
  const Pose a = TrueCameraMount(s, 1), b = TrueCameraMount(s, 1), c = TrueCameraMount(s, 2);
  EXPECT_TRUE(a.matrix() == b.matrix());
  EXPECT_FALSE(a.matrix() == c.matrix());
  double sum_mm = 0, sum_deg = 0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const Pose X = TrueCameraMount(s, seed);
    sum_mm += (X.translation() - s.camera.X_FC.translation()).squaredNorm() * 1e6;
    sum_deg += std::pow(AngleBetween(X.linear(), s.camera.X_FC.linear()) * 180 / M_PI, 2);
  }
  EXPECT_NEAR(std::sqrt(sum_mm / 200), 2.0 * std::sqrt(3.0), 0.5);  // 3 axes of 2 mm
  EXPECT_NEAR(std::sqrt(sum_deg / 200), 0.5 * std::sqrt(3.0), 0.15);
}

}  // namespace
}  // namespace kittwin::sim
