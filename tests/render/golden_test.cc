// Golden images of the paper cell's two overviews (iteration 0, arm placed by IK, noise off):
// tests/golden/<view>_depth.png (16-bit mm). A pixel may differ by 1 mm (float rounding near a
// half millimetre) and up to 0.5% of the pixels may differ more (edge pixels that a rasteriser
// change can flip). Regenerate after an intended change with
//   KITTWIN_UPDATE_GOLDEN=1 build/tests/golden_test
#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "cell_views.h"
#include "render/frame_writer.h"
#include "render/sensor_model.h"
#include "test_scenes.h"

namespace kittwin::render {
namespace {

std::filesystem::path GoldenPath(const std::string& view) {
  return std::filesystem::path(KITTWIN_SOURCE_DIR) / "tests" / "golden" / (view + "_depth.png");
}

void CheckGolden(const std::string& view) {
  if (!std::filesystem::exists(testing::PaperCellPath())) GTEST_SKIP() << "no paper cell scene";
  const auto cv = testing::MakeCellView(testing::PaperCellPath(), view);
  Renderer renderer;
  SensorSpec spec;
  spec.noise = false;
  Rng rng(0);
  const DepthFrame f =
      CaptureCarmine(renderer, SensorModel(spec), cv->meshes, cv->X_WC, cv->scene.camera.K, rng);
  const int W = f.K.width, H = f.K.height;
  const cv::Mat depth(H, W, CV_16UC1, const_cast<uint16_t*>(f.depth_mm.data()));
  const char* update = std::getenv("KITTWIN_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    ASSERT_TRUE(cv::imwrite(GoldenPath(view).string(), depth));
    WriteDepthPreview(std::filesystem::temp_directory_path() / (view + "_golden_preview.png"), f);
    GTEST_SKIP() << "wrote " << GoldenPath(view);
  }
  const cv::Mat golden = cv::imread(GoldenPath(view).string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(golden.empty()) << "missing " << GoldenPath(view)
                               << " (KITTWIN_UPDATE_GOLDEN=1 to make it)";
  ASSERT_EQ(golden.type(), CV_16UC1);
  ASSERT_EQ(golden.cols, W);
  ASSERT_EQ(golden.rows, H);
  int off = 0, valid = 0;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const int a = golden.at<uint16_t>(v, u), b = f.at(u, v);
      valid += a != 0;
      if (std::abs(a - b) > 1) ++off;
    }
  EXPECT_GT(valid, W * H / 2);
  EXPECT_LE(off, 0.005 * W * H) << off << " pixels differ by more than 1 mm from "
                                << GoldenPath(view);
}

TEST(Golden, PartsOverview) { CheckGolden("parts_overview"); }
TEST(Golden, BoxOverview) { CheckGolden("box_overview"); }

}  // namespace
}  // namespace kittwin::render
