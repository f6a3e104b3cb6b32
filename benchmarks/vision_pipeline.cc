// Speed of the vision pipeline on 640x480 frames (noise on): each stage, detection of one view,
// detection + matching of the overviews, and the same with ICP for every match.
#include <benchmark/benchmark.h>

#include "synthetic_scene.h"
#include "vision/pipeline.h"

namespace kittwin::vision {
namespace {

struct Frames {
  std::vector<testing::PartShape> parts = testing::PaperLikeParts();
  testing::Layout layout;
  PosedFrame objects, holes, both;
  Frames() {
    Rng rng(2016);
    layout = testing::RandomLayout(parts, rng, 0.0, 0.3, 0.0, -0.3);
    testing::NoiseOptions noise;
    noise.enabled = true;
    const Pose Xo = testing::LookDown(0.0, 0.3, 0.9, 0.1, 0.1);
    const Pose Xh = testing::LookDown(0.0, -0.3, 0.95, -0.1, -0.1);
    objects =
        testing::Render(testing::BuildScene(parts, layout, 0.00225, true, &Xo), Xo, noise, rng);
    holes = testing::Render(testing::BuildScene(parts, layout, 0.00225, true, &Xh), Xh, noise, rng);
  }
};

const Frames& F() {
  static const Frames f;
  return f;
}

cv::Mat Depth(const PosedFrame& f) {
  return cv::Mat(f.frame.K.height, f.frame.K.width, CV_16UC1,
                 const_cast<uint16_t*>(f.frame.depth_mm.data()));
}

void BM_RangeFilter(benchmark::State& st) {
  const auto& f = F().objects;
  const RangeFilter r;
  RangeFilter::Result res;  // reused, as the pipeline does
  for (auto _ : st) {
    r.Apply(Depth(f), f.frame.K, res);
    benchmark::DoNotOptimize(res.kept);
  }
}
BENCHMARK(BM_RangeFilter)->Unit(benchmark::kMillisecond);

void BM_EdgeDetector(benchmark::State& st) {
  const auto& f = F().objects;
  const auto rf = RangeFilter().Apply(Depth(f), f.frame.K);
  const EdgeDetector e;
  EdgeDetector::Result res;  // reused, as the pipeline does
  for (auto _ : st) {
    e.Apply(Depth(f), rf.keep, {}, res);
    benchmark::DoNotOptimize(res.kept.data);
  }
}
BENCHMARK(BM_EdgeDetector)->Unit(benchmark::kMillisecond);

void BM_DetectObjects(benchmark::State& st) {
  const Pipeline p;
  for (auto _ : st) benchmark::DoNotOptimize(p.Detect(F().objects, ViewKind::kObjects));
}
BENCHMARK(BM_DetectObjects)->Unit(benchmark::kMillisecond);

void BM_DetectHoles(benchmark::State& st) {
  const Pipeline p;
  for (auto _ : st) benchmark::DoNotOptimize(p.Detect(F().holes, ViewKind::kHoles));
}
BENCHMARK(BM_DetectHoles)->Unit(benchmark::kMillisecond);

void BM_Match(benchmark::State& st) {
  const Pipeline p;
  const auto o = p.Detect(F().objects, ViewKind::kObjects).detections;
  const auto h = p.Detect(F().holes, ViewKind::kHoles, nullptr, 100).detections;
  const MatchMode mode = st.range(0) ? MatchMode::kGlobal : MatchMode::kPaper;
  for (auto _ : st) benchmark::DoNotOptimize(p.Match(o, h, mode));
  st.SetLabel(ToString(mode));
}
BENCHMARK(BM_Match)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Detection in one frame + matching: per frame, the objects' frame detects objects and the
// box's frame holes; the figure per frame is half of this two-frame number.
void BM_OverviewsDetectAndMatch(benchmark::State& st) {
  const Pipeline p;
  for (auto _ : st) {
    const auto o = p.Detect(F().objects, ViewKind::kObjects).detections;
    const auto h = p.Detect(F().holes, ViewKind::kHoles, nullptr, 100).detections;
    benchmark::DoNotOptimize(p.Match(o, h, MatchMode::kGlobal));
  }
}
BENCHMARK(BM_OverviewsDetectAndMatch)->Unit(benchmark::kMillisecond);

void BM_OverviewsDetectMatchAndIcp(benchmark::State& st) {
  const Pipeline p;
  const IcpMode mode = st.range(0) ? IcpMode::kRobust : IcpMode::kPaper;
  for (auto _ : st) {
    const auto o = p.Detect(F().objects, ViewKind::kObjects).detections;
    const auto h = p.Detect(F().holes, ViewKind::kHoles, nullptr, 100).detections;
    const auto m = p.Match(o, h, MatchMode::kGlobal);
    // As `kittwin vision` runs them: every match's ICP at once, over OpenCV's threads.
    std::vector<std::pair<const Detection*, const Detection*>> pairs;
    for (const auto& mt : m.matches) pairs.emplace_back(&o[mt.object], &h[mt.hole - 100]);
    benchmark::DoNotOptimize(p.HoleRotations(pairs, mode));
  }
  st.SetLabel(std::string("7 x ICP ") + ToString(mode));
}
BENCHMARK(BM_OverviewsDetectMatchAndIcp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_IcpOnePair(benchmark::State& st) {
  const Pipeline p;
  const auto o = p.Detect(F().objects, ViewKind::kObjects).detections;
  const auto h = p.Detect(F().holes, ViewKind::kHoles, nullptr, 100).detections;
  const auto m = p.Match(o, h, MatchMode::kGlobal);
  const IcpMode mode = st.range(0) ? IcpMode::kRobust : IcpMode::kPaper;
  const auto& mt = m.matches.at(0);
  for (auto _ : st) benchmark::DoNotOptimize(p.HoleRotation(o[mt.object], h[mt.hole - 100], mode));
  st.SetLabel(ToString(mode));
}
BENCHMARK(BM_IcpOnePair)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kittwin::vision
