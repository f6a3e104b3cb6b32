#include "planning/time_parameterization.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.h"
#include "robot/ur10_kinematics.h"

namespace kittwin::planning {
namespace {

using robot::JointVector;

// Velocity and acceleration limits hold on the samples (finite differences), ends are at rest.
void ExpectWithinLimits(const robot::JointTrajectory& t, const TimingParams& p) {
  ASSERT_FALSE(t.empty());
  EXPECT_EQ(t.t_s.front(), 0.0);
  EXPECT_TRUE(t.qd.front().isZero());
  EXPECT_TRUE(t.qd.back().isZero());
  for (size_t i = 0; i < t.q.size(); ++i) {
    for (int j = 0; j < 6; ++j) EXPECT_LE(std::abs(t.qd[i][j]), p.max_velocity[j] * (1 + 1e-9));
    if (i == 0) continue;
    const double dt = t.t_s[i] - t.t_s[i - 1];
    ASSERT_GT(dt, 0.0);
    ASSERT_LE(dt, p.sample_dt_s + 1e-12);
    for (int j = 0; j < 6; ++j) {
      EXPECT_LE(std::abs(t.q[i][j] - t.q[i - 1][j]), p.max_velocity[j] * dt * (1 + 1e-9) + 1e-12);
      EXPECT_LE(std::abs(t.qd[i][j] - t.qd[i - 1][j]), p.max_acceleration[j] * dt * (1 + 1e-6) + 1e-9);
    }
  }
}

TEST(TimeParameterizationTest, SingleSegmentIsTheTrapezoid) {
  const TimingParams p;
  JointVector a = JointVector::Zero(), b = JointVector::Zero();
  b[0] = 2.0;  // one joint 2 rad: accelerate 0.75 s to 1.05 rad/s, cruise, decelerate
  const robot::JointTrajectory t = TimeParameterize({a, b}, p);
  const double ta = 1.05 / 1.4, sa = 0.5 * 1.4 * ta * ta;
  EXPECT_NEAR(t.duration_s(), 2 * ta + (2.0 - 2 * sa) / 1.05, 1e-9);
  EXPECT_EQ(t.q.back(), b);
  ExpectWithinLimits(t, p);
  // Short move: a triangle.
  b[0] = 0.2;
  const robot::JointTrajectory s = TimeParameterize({a, b}, p);
  EXPECT_NEAR(s.duration_s(), 2 * std::sqrt(0.2 / 1.4), 1e-9);
}

TEST(TimeParameterizationTest, MultiJointIsSynchronizedByTheSlowestJoint) {
  TimingParams p;
  p.max_velocity << 1.0, 2.0, 2.0, 2.0, 2.0, 2.0;
  JointVector a = JointVector::Zero(), b;
  b << 3.0, 1.0, -2.0, 0.5, 0.0, 0.1;
  const robot::JointTrajectory t = TimeParameterize({a, b}, p);
  ExpectWithinLimits(t, p);
  // Every sample lies on the straight segment.
  for (const JointVector& q : t.q) {
    const double f = q[0] / 3.0;
    EXPECT_LT((q - f * b).norm(), 1e-9);
  }
  // Joint 0 reaches its velocity bound in the cruise.
  double peak = 0;
  for (const JointVector& qd : t.qd) peak = std::max(peak, std::abs(qd[0]));
  EXPECT_NEAR(peak, 1.0, 1e-9);
}

TEST(TimeParameterizationTest, StopsAtSharpCornersAndPassesWaypoints) {
  const TimingParams p;
  JointVector a = JointVector::Zero(), b = a, c = a;
  b[0] = 1.0;
  c[0] = 1.0;
  c[1] = 1.0;  // a right angle at b
  const robot::JointTrajectory t = TimeParameterize({a, b, c}, p);
  ExpectWithinLimits(t, p);
  bool through_b = false;
  for (size_t i = 0; i < t.q.size(); ++i)
    if ((t.q[i] - b).norm() < 1e-12) {
      through_b = true;
      EXPECT_TRUE(t.qd[i].isZero());
    }
  EXPECT_TRUE(through_b);
}

TEST(TimeParameterizationTest, DenseSmoothPathIsOneProfile) {
  const TimingParams p;
  std::vector<JointVector> path;
  for (int i = 0; i <= 100; ++i) {
    JointVector q = JointVector::Zero();
    q[0] = 0.01 * i;
    q[1] = 0.2 * std::sin(0.01 * i);  // gently curved
    path.push_back(q);
  }
  const robot::JointTrajectory t = TimeParameterize(path, p);
  int stops = 0;
  for (size_t i = 1; i + 1 < t.qd.size(); ++i)
    if (t.qd[i].norm() < 1e-12) ++stops;
  EXPECT_EQ(stops, 0);
  EXPECT_EQ(t.q.back(), path.back());
  ExpectWithinLimits(t, p);
}

// The largest flange speed between consecutive samples (m/s).
double MaxFlangeSpeed(const robot::JointTrajectory& t, const robot::Ur10Kinematics& kin) {
  double v = 0;
  for (size_t i = 1; i < t.q.size(); ++i) {
    const double d = (kin.Forward(t.q[i]).translation() - kin.Forward(t.q[i - 1]).translation()).norm();
    v = std::max(v, d / (t.t_s[i] - t.t_s[i - 1]));
  }
  return v;
}

TEST(TimeParameterizationTest, FlangeSpeedCapHoldsOnEverySample) {
  // The arm stretched out and swung about the base: 1 rad/s on the base is ~1.2 m/s at the flange.
  const robot::Ur10Kinematics kin;
  JointVector a, b, c;
  a << -0.5, -0.3, 0.3, -1.5, -1.5, 0;
  b << 0.5, -0.4, 0.5, -1.5, -1.5, 0;
  c << 0.9, -0.2, 0.2, -1.4, -1.5, 0.3;
  TimingParams p;
  const double free_speed = MaxFlangeSpeed(TimeParameterize({a, b, c}, p), kin);
  ASSERT_GT(free_speed, 0.6);
  p.max_flange_speed_m_s = 0.25;
  p.flange_position = [&](const JointVector& q) { return Eigen::Vector3d(kin.Forward(q).translation()); };
  const robot::JointTrajectory t = TimeParameterize({a, b, c}, p);
  ExpectWithinLimits(t, p);
  EXPECT_LE(MaxFlangeSpeed(t, kin), 0.25 * (1 + 1e-3));
  EXPECT_GT(MaxFlangeSpeed(t, kin), 0.2);  // the cap bounds, it does not crawl
  EXPECT_TRUE(t.q.back().isApprox(c));
}

TEST(TimeParameterizationTest, DegenerateInputs) {
  EXPECT_TRUE(TimeParameterize({}).empty());
  const JointVector a = JointVector::Constant(0.3);
  const robot::JointTrajectory one = TimeParameterize({a, a, a});
  ASSERT_EQ(one.q.size(), 1u);
  EXPECT_EQ(one.duration_s(), 0.0);
}

TEST(TimeParameterizationTest, RandomPathsRespectLimits) {
  Rng rng(5);
  TimingParams p;
  for (int k = 0; k < 20; ++k) {
    std::vector<JointVector> path;
    for (int i = 0; i < 5; ++i) {
      JointVector q;
      for (int j = 0; j < 6; ++j) q[j] = rng.Uniform(-2, 2);
      path.push_back(q);
    }
    const robot::JointTrajectory t = TimeParameterize(path, p);
    ExpectWithinLimits(t, p);
    EXPECT_EQ(t.q.back(), path.back());
  }
}

}  // namespace
}  // namespace kittwin::planning
