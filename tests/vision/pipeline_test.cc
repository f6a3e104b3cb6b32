// Pipeline on synthetic frames: the paper-like part set on a table and the box plate with its
// pockets, noise on, random layouts: every part and pocket found, nothing spurious, matched.
#include "vision/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "synthetic_scene.h"

namespace kittwin::vision {
namespace {

using testing::BuildScene;
using testing::LookDown;
using testing::NoiseOptions;
using testing::PaperLikeParts;
using testing::RandomLayout;
using testing::Render;

double AngleDiff(double a, double b, double period) {
  double d = std::fmod(a - b, period);
  if (d < -period / 2) d += period;
  if (d > period / 2) d -= period;
  return std::abs(d);
}

TEST(PipelineTest, FindsAllPartsAndPocketsInOverviews) {
  const auto parts = PaperLikeParts();
  Rng rng(7);
  const auto layout = RandomLayout(parts, rng, 0.0, 0.3, 0.0, -0.3);
  NoiseOptions noise;
  noise.enabled = true;
  const Pose X_obj = LookDown(0.0, 0.3, 0.9, 0.0, 0.1);
  const Pose X_box = LookDown(0.0, -0.3, 0.95, 0.0, -0.1);
  const auto scene_obj = BuildScene(parts, layout, 0.00225, true, &X_obj);
  const auto scene_box = BuildScene(parts, layout, 0.00225, true, &X_box);
  Rng nrng(11);
  const PosedFrame fo = Render(scene_obj, X_obj, noise, nrng);
  const PosedFrame fb = Render(scene_box, X_box, noise, nrng);
  const char* dbg = std::getenv("KITTWIN_VISION_DEBUG_DIR");
  std::unique_ptr<DebugSink> sink;
  if (dbg) sink = std::make_unique<DebugSink>(dbg);
  const Pipeline pipe;
  const auto objects = pipe.Detect(fo, ViewKind::kObjects, sink.get());
  const auto holes = pipe.Detect(fb, ViewKind::kHoles, sink.get(), 100);
  for (const auto& r : objects.rejected) std::printf("obj rejected %s %s\n", r.rule.c_str(), r.detail.c_str());
  for (const auto& r : holes.rejected) std::printf("hole rejected %s %s\n", r.rule.c_str(), r.detail.c_str());
  EXPECT_EQ(objects.detections.size(), 7u);
  EXPECT_EQ(holes.detections.size(), 7u);
  const auto m = pipe.Match(objects.detections, holes.detections, MatchMode::kGlobal, sink.get());
  EXPECT_EQ(m.matches.size(), 7u);
}

}  // namespace
}  // namespace kittwin::vision
