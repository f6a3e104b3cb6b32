// CalibrateBoard on exactly projected corners (no rendering): the intrinsics and the hand-eye
// mount come back to well under a micrometre; with 0.1 px of corner noise, to under a
// millimetre. BoardCornerPoints' order and the too-few-views outcome.
#include "vision/board_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.h"

namespace kittwin::vision {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Synthetic {
  CameraIntrinsics K{640, 480, 583.0, 579.0, 319.5, 239.5};
  Pose X_FC = PoseFromXyzRpy(0.002, 0.093, 0.037, 0.4 * kDeg, -0.7 * kDeg, 0.3 * kDeg);
  Pose X_BP = PoseFromXyzRpy(0.65, -0.02, 0.003, 0, 0, 0.1);
  BoardGeometry board;
};

// Views from above the board at varied tilts; the corners projected with K (+ noise).
std::vector<BoardView> Views(const Synthetic& s, int n, double noise_px, Rng& rng) {
  std::vector<BoardView> out;
  for (int k = 0; k < n; ++k) {
    const double az = 2 * M_PI * k / n, tilt = 0.5 + 0.15 * (k % 3);
    // Camera 0.5 m from the board's centre, tilted from its normal, looking at the centre.
    const Eigen::Vector3d eye(0.5 * std::sin(tilt) * std::cos(az), 0.5 * std::sin(tilt) * std::sin(az),
                              0.5 * std::cos(tilt));
    const Eigen::Vector3d z = -eye.normalized();
    const Eigen::Vector3d up(std::cos(0.2 * k), std::sin(0.2 * k), 0);
    const Eigen::Vector3d y = -(up - up.dot(z) * z).normalized();
    Pose X_PC_look = Pose::Identity();
    X_PC_look.linear() << y.cross(z), y, z;
    X_PC_look.translation() = eye;
    const Pose X_BF = s.X_BP * X_PC_look * s.X_FC.inverse();
    BoardView v;
    v.X_BF = X_BF;
    for (const Eigen::Vector3d& p_P : BoardCornerPoints(s.board)) {
      const Eigen::Vector3d p_C = X_PC_look.inverse() * p_P;
      v.corners_px.emplace_back(s.K.fx * p_C.x() / p_C.z() + s.K.cx + rng.Normal(0, noise_px),
                                s.K.fy * p_C.y() / p_C.z() + s.K.cy + rng.Normal(0, noise_px));
    }
    out.push_back(v);
  }
  return out;
}

TEST(BoardCalibration, CornerOrderIsRowByRowFromTheBlackCorner) {
  const std::vector<Eigen::Vector3d> p = BoardCornerPoints({9, 6, 0.025});
  ASSERT_EQ(p.size(), 54u);
  EXPECT_NEAR(p[0].x(), -0.1, 1e-12);
  EXPECT_NEAR(p[0].y(), -0.0625, 1e-12);
  EXPECT_NEAR(p[1].x() - p[0].x(), 0.025, 1e-12);
  EXPECT_NEAR(p[9].y() - p[0].y(), 0.025, 1e-12);
}

TEST(BoardCalibration, ExactCornersGiveTheTrueCameraAndMount) {
  const Synthetic s;
  Rng rng(1);
  const BoardCalibration r = CalibrateBoard(Views(s, 8, 0.0, rng), s.board, s.K);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT(r.reprojection_rms_px, 1e-3);
  EXPECT_NEAR(r.K.fx, s.K.fx, 1e-3);
  EXPECT_NEAR(r.K.cy, s.K.cy, 1e-3);
  EXPECT_LT((r.X_FC.translation() - s.X_FC.translation()).norm(), 1e-6);
  EXPECT_LT(AngleBetween(r.X_FC.linear(), s.X_FC.linear()), 1e-6);
  EXPECT_LT(r.hand_eye_rms_m, 1e-6);
}

TEST(BoardCalibration, TenthOfAPixelNoiseGivesTheMountToUnderAMillimetre) {
  Synthetic s;
  s.K.fx = 590;  // the guess is the nominal 583: calibrateCamera finds the true one
  Rng rng(2);
  const BoardCalibration r = CalibrateBoard(Views(s, 12, 0.1, rng), s.board, Synthetic{}.K);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.reprojection_rms_px, 0.1 * std::sqrt(2.0), 0.03);  // RMS of 2D errors
  EXPECT_NEAR(r.K.fx, 590, 1.0);
  EXPECT_LT((r.X_FC.translation() - s.X_FC.translation()).norm(), 1e-3);  // 0.71 mm
  EXPECT_LT(AngleBetween(r.X_FC.linear(), s.X_FC.linear()), 0.1 * kDeg);  // 0.069 deg
}

TEST(BoardCalibration, FewerThanThreeViewsIsAnOutcomeNotAThrow) {
  const Synthetic s;
  Rng rng(3);
  const BoardCalibration r = CalibrateBoard(Views(s, 2, 0.0, rng), s.board, s.K);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("at least 3"), std::string::npos);
}

TEST(BoardCalibration, AFrameWithoutColourHasNoCorners) {
  DepthFrame f;
  f.K = {640, 480, 583, 579, 319.5, 239.5};
  EXPECT_FALSE(FindBoardCorners(f, {}).has_value());
}

}  // namespace
}  // namespace kittwin::vision
