// The Carmine sensor model: exact depth with noise off, range limits, the noise statistics on a
// flat plane against the model's sigma, projector shadows on the side away from the projector
// (and agreeing with an independent render from the projector), determinism and bad specs.
#include "render/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "test_scenes.h"

namespace kittwin::render {
namespace {

using testing::Box;
using testing::Carmine;
using testing::LookDown;
using testing::Plane;

Renderer& Shared() {
  static Renderer renderer;
  return renderer;
}

SensorSpec Only(bool quantization, bool axial, bool lateral, bool shadows) {
  SensorSpec s;
  s.quantization = quantization;
  s.axial = axial;
  s.lateral = lateral;
  s.shadows = shadows;
  return s;
}

SensorSpec Off() {
  SensorSpec s;
  s.noise = false;
  return s;
}

struct BoxScene {
  geometry::TriangleMesh plane = Plane(10.0);
  Eigen::Vector3d size{0.12, 0.08, 0.2};
  geometry::TriangleMesh box = Box(size);
  Pose X_WB = PoseFromXyzRpy(0.0, 0.0, 0.1, 0, 0, 0);
  std::vector<PosedMesh> meshes() const {
    return {{&plane, Pose::Identity(), {0.5f, 0.5f, 0.5f}}, {&box, X_WB, {0.8f, 0.3f, 0.2f}}};
  }
};

TEST(SensorModel, NoiseOffGivesExactDepthInMillimetres) {
  const geometry::TriangleMesh plane = Plane(10.0);
  const CameraIntrinsics K = Carmine();
  const Pose X_WP = PoseFromXyzRpy(0, 0, 0, 0.4, 0.2, 0.1);
  const Pose X_WC = LookDown(0.9);
  const RenderedView view = Shared().Render({{&plane, X_WP, {1, 1, 1}}}, X_WC, K);
  Rng rng(1);
  const DepthFrame f = SensorModel(Off()).Apply(view, rng);
  const Eigen::Vector3d n_C = X_WC.linear().transpose() * X_WP.linear().col(2);
  const Eigen::Vector3d p_C = X_WC.inverse() * X_WP.translation();
  int valid = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const double z =
          n_C.dot(p_C) / n_C.dot(Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1));
      if (z < 0.35 || z > 1.4) continue;  // near the limits rounding may fall either way
      if (std::abs(z - 0.35) < 1e-3 || std::abs(z - 1.4) < 1e-3) continue;
      ASSERT_NE(f.at(u, v), 0) << u << "," << v;
      // 0.5 mm of rounding to whole millimetres plus the renderer's float error (< 5 um).
      EXPECT_LE(std::abs(f.at(u, v) * 1e-3 - z), 0.5e-3 + 5e-6) << u << "," << v;
      ++valid;
    }
  EXPECT_GT(valid, 250000);
  EXPECT_EQ(f.rgb, view.rgb);
}

TEST(SensorModel, BoxWithNoiseOffIsExactAndSharp) {
  BoxScene s;
  const CameraIntrinsics K = Carmine();
  const RenderedView view = Shared().Render(s.meshes(), LookDown(0.8), K);
  Rng rng(2);
  const DepthFrame f = SensorModel(Off()).Apply(view, rng);
  int top = 0, floor = 0;
  for (uint16_t d : f.depth_mm) {
    if (d == 600) ++top;
    if (d == 800) ++floor;
    EXPECT_TRUE(d == 600 || d == 800) << d;
  }
  EXPECT_GT(top, 8000);
  EXPECT_GT(floor, 200000);
}

TEST(SensorModel, NothingOutsideTheValidRange) {
  const geometry::TriangleMesh plane = Plane(20.0);
  const CameraIntrinsics K = Carmine(160, 120);
  for (double d : {0.3, 0.34, 1.45, 2.0})
    for (bool noise : {false, true}) {
      SensorSpec spec;
      spec.noise = noise;
      const RenderedView view =
          Shared().Render({{&plane, Pose::Identity(), {1, 1, 1}}}, LookDown(d), K);
      Rng rng(3);
      const DepthFrame f = SensorModel(spec).Apply(view, rng);
      int valid = 0;
      for (uint16_t v : f.depth_mm) valid += v != 0;
      EXPECT_LT(valid, d > 1 ? 200 : 1) << d << " m, noise " << noise;  // noise may pull a few in
      for (uint16_t v : f.depth_mm) EXPECT_TRUE(v == 0 || (v >= 350 && v <= 1400)) << v;
    }
  // A tilted plane spanning 0.2-2.5 m with full noise: every value stays inside 350-1400 mm.
  const RenderedView tilted = Shared().Render(
      {{&plane, PoseFromXyzRpy(0, 0, 0, 0.9, 0, 0), {1, 1, 1}}}, LookDown(1.0), Carmine());
  Rng rng(4);
  const DepthFrame f = SensorModel().Apply(tilted, rng);
  int valid = 0;
  for (uint16_t v : f.depth_mm) {
    EXPECT_TRUE(v == 0 || (v >= 350 && v <= 1400)) << v;
    valid += v != 0;
  }
  EXPECT_GT(valid, 50000);
}

// The std of the depth error on a flat plane: within 15% of the model's sigma.
void ExpectPlaneSigma(double d, const SensorSpec& spec) {
  const geometry::TriangleMesh plane = Plane(10.0);
  const CameraIntrinsics K = Carmine();
  const RenderedView view =
      Shared().Render({{&plane, Pose::Identity(), {1, 1, 1}}}, LookDown(d), K);
  Rng rng(42);
  const DepthFrame f = SensorModel(spec).Apply(view, rng);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (uint16_t v : f.depth_mm) {
    if (!v) continue;
    const double e = v * 1e-3 - d;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  ASSERT_GT(n, 290000);
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  const double expected = ExpectedDepthSigma(d, 0.0, K.fx, spec);
  EXPECT_NEAR(sigma, expected, 0.15 * expected) << "at " << d << " m";
  std::printf("plane at %.2f m (q%d a%d l%d s%d): sigma %.3f mm, model %.3f mm, mean %+.3f mm\n", d,
              spec.quantization, spec.axial, spec.lateral, spec.shadows, sigma * 1e3,
              expected * 1e3, mean * 1e3);
  EXPECT_LT(std::abs(mean), 0.5e-3 + 0.3 * expected) << "biased at " << d << " m";
}

TEST(SensorModel, PlaneNoiseMatchesTheModelAt60cmAnd1m) {
  for (double d : {0.6, 1.0}) {
    ExpectPlaneSigma(d, SensorSpec{});                     // everything on
    ExpectPlaneSigma(d, Only(false, true, false, false));  // axial only
  }
  EXPECT_NEAR(NguyenAxialSigma(1.0, 0.0), 0.0012 + 0.0019 * 0.36, 1e-12);
  EXPECT_NEAR(NguyenAxialSigma(1.0, 70 * M_PI / 180),
              0.0012 + 0.0019 * 0.36 + 0.0001 * std::pow(70.0 / 20.0, 2), 1e-9);
  EXPECT_NEAR(NguyenLateralSigmaPx(0.0), 0.8, 1e-12);
}

TEST(SensorModel, QuantizationGivesDisparitySteps) {
  const geometry::TriangleMesh plane = Plane(10.0);
  const CameraIntrinsics K = Carmine(64, 48);
  const SensorSpec spec = Only(true, false, false, false);
  const double fb = spec.baseline_m * K.fx;
  for (double d : {0.5, 0.9, 1.3}) {
    const RenderedView view =
        Shared().Render({{&plane, Pose::Identity(), {1, 1, 1}}}, LookDown(d), K);
    Rng rng(5);
    const DepthFrame f = SensorModel(spec).Apply(view, rng);
    const double expected = fb / (std::round(fb / d / 0.125) * 0.125);
    EXPECT_EQ(f.at(32, 24), static_cast<uint16_t>(std::lround(expected * 1000))) << d;
    EXPECT_LE(std::abs(expected - d), QuantizationStep(d, K.fx, spec) / 2 + 1e-9);
  }
}

TEST(SensorModel, ShadowsFallOnTheSideAwayFromTheProjector) {
  BoxScene s;
  const CameraIntrinsics K = Carmine();
  const double h = 0.8, top = h - s.size.z();
  const RenderedView view = Shared().Render(s.meshes(), LookDown(h), K);
  Rng rng(6);
  const DepthFrame f = SensorModel(Only(false, false, false, true)).Apply(view, rng);
  // The projector is at +x of the camera (image right): the shadow is left of the box, and as
  // wide as the disparity difference between the box top and the floor.
  const double width = K.fx * 0.075 * (1 / top - 1 / h);
  const int v = K.height / 2;
  int left_edge = -1, right_edge = -1;
  for (int u = 0; u < K.width; ++u)
    if (std::abs(view.depth(u, v) - top) < 1e-4) {
      if (left_edge < 0) left_edge = u;
      right_edge = u;
    }
  ASSERT_GT(left_edge, 0);
  int shadow_left = 0;
  for (int u = left_edge - 1; u >= 0 && f.at(u, v) == 0; --u) ++shadow_left;
  EXPECT_NEAR(shadow_left, width, 1.0);
  for (int u = right_edge + 1; u < K.width; ++u) EXPECT_NE(f.at(u, v), 0) << u;
  for (int u = left_edge; u <= right_edge; ++u) EXPECT_EQ(f.at(u, v), 600) << u;
  // Shadowed pixels only ever sit just left of a depth edge whose near side is to their right.
  const std::vector<uint8_t> mask = ProjectorShadowMask(view, 0.075);
  for (int vv = 0; vv < K.height; ++vv)
    for (int u = 0; u < K.width; ++u)
      if (mask[static_cast<size_t>(vv) * K.width + u]) {
        bool nearer_to_the_right = false;
        for (int k = u + 1; k < std::min(K.width, u + 40) && !nearer_to_the_right; ++k)
          nearer_to_the_right = view.depth(k, vv) < view.depth(u, vv) - 0.05;
        EXPECT_TRUE(nearer_to_the_right) << u << "," << vv;
      }
}

TEST(SensorModel, ScanlineShadowsAgreeWithARenderFromTheProjector) {
  BoxScene s;
  const CameraIntrinsics K = Carmine();
  const std::vector<PosedMesh> meshes = {
      s.meshes()[0],
      s.meshes()[1],
      {&s.box, PoseFromXyzRpy(0.15, 0.1, 0.05, 0.3, 0.2, 0.7), {1, 1, 1}}};
  const Pose X_WC = LookDown(0.9) * PoseFromXyzRpy(0, 0, 0, 0.1, -0.15, 0.2);
  const RenderedView cam = Shared().Render(meshes, X_WC, K);
  const Pose X_WProj = X_WC * Pose(Eigen::Translation3d(0.075, 0, 0));
  const RenderedView proj = Shared().Render(meshes, X_WProj, K);
  const std::vector<uint8_t> mask = ProjectorShadowMask(cam, 0.075);
  int disagree = 0, shadowed = 0, valid = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const float z = cam.depth(u, v);
      if (z <= 0) continue;
      ++valid;
      const double up = u - K.fx * 0.075 / z;  // same row: rectified pair
      const int u0 = static_cast<int>(std::floor(up));
      if (u0 < 0 || u0 + 1 >= K.width) continue;
      // Visible if the projector sees nothing nearer than this point at its projector column.
      const double zp = std::max(proj.depth(u0, v), proj.depth(u0 + 1, v));
      const bool lit = z <= zp + 1e-3;
      const bool shadow = mask[static_cast<size_t>(v) * K.width + u] != 0;
      shadowed += shadow;
      disagree += lit == shadow;
    }
  EXPECT_GT(shadowed, 1000);
  EXPECT_LT(disagree, 0.002 * valid) << disagree << " of " << valid;
}

TEST(SensorModel, LateralShiftJitsEdgesOnly) {
  BoxScene s;
  const CameraIntrinsics K = Carmine();
  const RenderedView view = Shared().Render(s.meshes(), LookDown(0.8), K);
  Rng rng(7);
  const DepthFrame f = SensorModel(Only(false, false, true, false)).Apply(view, rng);
  Rng rng0(7);
  const DepthFrame exact = SensorModel(Off()).Apply(view, rng0);
  int changed = 0, changed_far_from_edges = 0;
  for (int v = 4; v < K.height - 4; ++v)
    for (int u = 4; u < K.width - 4; ++u) {
      if (f.at(u, v) == exact.at(u, v)) continue;
      ++changed;
      bool near_edge = false;
      for (int dv = -4; dv <= 4; ++dv)
        for (int du = -4; du <= 4; ++du) near_edge |= exact.at(u + du, v + dv) != exact.at(u, v);
      changed_far_from_edges += !near_edge;
    }
  EXPECT_GT(changed, 200);  // the box outline is ragged
  EXPECT_EQ(changed_far_from_edges, 0);
}

TEST(SensorModel, SameRngSameFrameOtherSeedOtherFrame) {
  BoxScene s;
  const CameraIntrinsics K = Carmine(160, 120);
  const RenderedView view = Shared().Render(s.meshes(), LookDown(0.8), K);
  const SensorModel model;
  Rng a(11), b(11), c(12);
  const DepthFrame fa = model.Apply(view, a), fb = model.Apply(view, b), fc = model.Apply(view, c);
  EXPECT_EQ(fa.depth_mm, fb.depth_mm);
  EXPECT_NE(fa.depth_mm, fc.depth_mm);
}

TEST(SensorModel, CaptureCarmineRendersAndApplies) {
  BoxScene s;
  Rng rng(8);
  const DepthFrame f =
      CaptureCarmine(Shared(), SensorModel(Off()), s.meshes(), LookDown(0.8), Carmine(), rng);
  EXPECT_EQ(f.at(320, 240), 600);
  EXPECT_EQ(f.rgb.size(), 640u * 480u * 3u);
}

TEST(SensorModel, BadSpecIsAClearError) {
  SensorSpec s;
  s.max_range_m = 0.2;
  EXPECT_THROW(SensorModel{s}, InputError);
  s = SensorSpec{};
  s.baseline_m = 0;
  try {
    SensorModel m(s);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("baseline_m"), std::string::npos) << e.what();
  }
  s = SensorSpec{};
  s.disparity_step_px = -1;
  EXPECT_THROW(SensorModel{s}, InputError);
}

}  // namespace
}  // namespace kittwin::render
