// Pipeline on synthetic frames (exact ray casting of extruded polygons with structured-light-like
// noise, shadows and dropouts): the paper-like part set on a table and the box plate with its
// pockets, random layouts: every part and pocket found with nothing spurious, matched, and from a
// close top view the centroid, PCA axis and ICP rotation within the tolerances.
// KITTWIN_VISION_LAYOUTS=N runs N layouts (default 3); KITTWIN_VISION_DEBUG_DIR writes pictures.
#include "vision/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "common/error.h"
#include "synthetic_scene.h"

namespace kittwin::vision {
namespace {

using testing::BuildScene;
using testing::Layout;
using testing::LookDown;
using testing::NoiseOptions;
using testing::PaperLikeParts;
using testing::PartShape;
using testing::RandomLayout;
using testing::Render;

int Layouts() {
  const char* n = std::getenv("KITTWIN_VISION_LAYOUTS");
  return n ? std::max(1, std::atoi(n)) : 3;
}

std::unique_ptr<DebugSink> Sink(const std::string& sub) {
  const char* dbg = std::getenv("KITTWIN_VISION_DEBUG_DIR");
  if (!dbg) return nullptr;
  return std::make_unique<DebugSink>(std::filesystem::path(dbg) / sub);
}

double WrapPi(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return a - M_PI;
}

// The rotations that map an outline onto itself (within 0.3 mm RMS), 0 included: applied to
// the pocket's outline, the rotations at which the part fits its pocket.
std::vector<double> SelfSymmetries(const testing::Ring& outline) {
  std::vector<Eigen::Vector2d> poly(outline.begin(), outline.end());
  const auto pts = ResampleClosed(poly, 0.001);
  const auto dense = ResampleClosed(poly, 0.0001);
  std::vector<double> out;
  for (int k = 0; k < 720; ++k) {
    const double a = 2 * M_PI * k / 720;
    const double c = std::cos(a), s = std::sin(a);
    double sum = 0;
    for (const auto& p : pts) {
      const Eigen::Vector2d q(c * p.x() - s * p.y(), s * p.x() + c * p.y());
      double best = 1e9;
      for (const auto& r : dense) best = std::min(best, (q - r).squaredNorm());
      sum += best;
    }
    if (std::sqrt(sum / pts.size()) < 0.0003) out.push_back(WrapPi(a));
  }
  return out;
}

struct Frames {
  Layout layout;
  PosedFrame objects, holes;
};

Frames MakeFrames(const std::vector<PartShape>& parts, uint64_t seed) {
  Rng rng = Rng::ForIteration(42, seed);
  Rng lr = rng.Derive("layout"), nr = rng.Derive("noise"), cr = rng.Derive("camera");
  Frames f;
  f.layout = RandomLayout(parts, lr, 0.0, 0.3, 0.0, -0.3);
  NoiseOptions noise;
  noise.enabled = true;
  const Pose X_obj = LookDown(cr.Uniform(-0.02, 0.02), 0.3 + cr.Uniform(-0.02, 0.02),
                              cr.Uniform(0.85, 0.95), cr.Uniform(-0.2, 0.2), cr.Uniform(-0.15, 0.15));
  const Pose X_box = LookDown(cr.Uniform(-0.02, 0.02), -0.3 + cr.Uniform(-0.02, 0.02),
                              cr.Uniform(0.9, 1.0), cr.Uniform(-0.2, 0.2), cr.Uniform(-0.15, 0.15));
  f.objects = Render(BuildScene(parts, f.layout, 0.00225, true, &X_obj), X_obj, noise, nr);
  f.holes = Render(BuildScene(parts, f.layout, 0.00225, true, &X_box), X_box, noise, nr);
  return f;
}

// Index of the truth part/pocket whose centre is nearest to the detection (within 15 mm).
int Nearest(const Detection& d, const std::vector<testing::Placed>& truth) {
  int best = -1;
  double bd = 0.015;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double e = std::hypot(d.centroid_W.x() - truth[i].x, d.centroid_W.y() - truth[i].y);
    if (e < bd) {
      bd = e;
      best = truth[i].part;
    }
  }
  return best;
}

TEST(PipelineTest, OverviewsDetectAndMatchAcrossRandomLayouts) {
  const auto parts = PaperLikeParts();
  const Pipeline pipe;
  int complete = 0, paper_ok = 0, global_ok = 0, total = 0;
  const int n = Layouts();
  for (int it = 0; it < n; ++it) {
    const Frames f = MakeFrames(parts, it);
    auto sink = Sink("overview_" + std::to_string(it));
    const auto objects = pipe.Detect(f.objects, ViewKind::kObjects, sink.get()).detections;
    const auto holes = pipe.Detect(f.holes, ViewKind::kHoles, sink.get(), 100).detections;
    // Every detection is a real part / pocket (nothing spurious), each one once.
    std::vector<int> obj_part, hole_part;
    for (const auto& d : objects) obj_part.push_back(Nearest(d, f.layout.parts));
    for (const auto& d : holes) hole_part.push_back(Nearest(d, f.layout.pockets));
    bool ok = objects.size() == parts.size() && holes.size() == parts.size();
    for (int p : obj_part) ok = ok && p >= 0;
    for (int p : hole_part) ok = ok && p >= 0;
    if (ok) ++complete;
    EXPECT_TRUE(ok) << "layout " << it << ": " << objects.size() << " objects, " << holes.size()
                    << " holes";
    for (MatchMode mode : {MatchMode::kPaper, MatchMode::kGlobal}) {
      const auto m = pipe.Match(objects, holes, mode, mode == MatchMode::kGlobal ? sink.get() : nullptr);
      for (const auto& mt : m.matches) {
        const int o = obj_part[mt.object];
        const int h = hole_part[mt.hole - 100];
        if (o >= 0 && o == h) ++(mode == MatchMode::kPaper ? paper_ok : global_ok);
      }
    }
    total += static_cast<int>(parts.size());
  }
  std::printf("layouts %d: complete %d, matching paper %d/%d, global %d/%d\n", n, complete,
              paper_ok, total, global_ok, total);
  EXPECT_GE(complete, 0.99 * n);
  EXPECT_GE(paper_ok, 0.95 * total);
  EXPECT_GE(global_ok, 0.99 * total);
}

// The ICPs of all matches at once (over OpenCV's threads, as `kittwin vision` runs them) give
// what each gives alone, in both modes, bit for bit.
TEST(PipelineTest, HoleRotationsOfAllMatchesEqualEachAlone) {
  const auto parts = PaperLikeParts();
  const Pipeline pipe;
  for (int it = 0; it < 2; ++it) {
    const Frames f = MakeFrames(parts, it);
    const auto objects = pipe.Detect(f.objects, ViewKind::kObjects).detections;
    const auto holes = pipe.Detect(f.holes, ViewKind::kHoles, nullptr, 100).detections;
    const auto m = pipe.Match(objects, holes, MatchMode::kGlobal);
    std::vector<std::pair<const Detection*, const Detection*>> pairs;
    for (const auto& mt : m.matches) pairs.emplace_back(&objects[mt.object], &holes[mt.hole - 100]);
    ASSERT_EQ(pairs.size(), parts.size());
    for (IcpMode mode : {IcpMode::kPaper, IcpMode::kRobust}) {
      const std::vector<IcpResult> all = pipe.HoleRotations(pairs, mode);
      ASSERT_EQ(all.size(), pairs.size());
      for (size_t i = 0; i < pairs.size(); ++i) {
        const IcpResult one = pipe.HoleRotation(*pairs[i].first, *pairs[i].second, mode);
        EXPECT_EQ(all[i].angle_rad, one.angle_rad) << "layout " << it << " pair " << i;
        EXPECT_EQ(all[i].rms_m, one.rms_m) << "layout " << it << " pair " << i;
        EXPECT_EQ(all[i].translation, one.translation) << "layout " << it << " pair " << i;
        EXPECT_EQ(all[i].symmetric, one.symmetric) << "layout " << it << " pair " << i;
      }
    }
  }
  EXPECT_TRUE(pipe.HoleRotations({}, IcpMode::kRobust).empty());
}

// The frame dump the program hands in keeps every frame Detect sees (numbered, with its view and
// detections) and every ICP asked for; without one nothing is written.
TEST(PipelineTest, AFrameDumpKeepsEveryFrameAndIcp) {
  const auto parts = PaperLikeParts();
  const Frames f = MakeFrames(parts, 0);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("kittwin_dump_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto dump = std::make_shared<FrameDump>(dir);
  const Pipeline plain, pipe(VisionParams{}, dump), other(VisionParams{}, dump);
  plain.Detect(f.objects, ViewKind::kObjects);
  EXPECT_FALSE(std::filesystem::exists(dir));
  const auto objects = pipe.Detect(f.objects, ViewKind::kObjects).detections;
  // A second pipeline with the same dump numbers on.
  const auto holes = other.Detect(f.holes, ViewKind::kHoles, nullptr, 100).detections;
  ASSERT_FALSE(objects.empty());
  ASSERT_FALSE(holes.empty());
  pipe.HoleRotation(objects[0], holes[0], IcpMode::kRobust);
  plain.Detect(f.holes, ViewKind::kHoles);
  EXPECT_TRUE(std::filesystem::exists(dir / "0000_objects" / "depth.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "0000_objects" / "camera.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "0001_holes" / "detections.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "0002_holes"));
  EXPECT_TRUE(std::filesystem::exists(
      dir / ("icp_0000_" + std::to_string(objects[0].id) + "_" + std::to_string(holes[0].id) +
             ".png")));
  std::filesystem::remove_all(dir);
}

TEST(PipelineTest, CloseTopViewCentroidAxisAndRotation) {
  const auto parts = PaperLikeParts();
  const Pipeline pipe;
  const int n = std::max(1, Layouts() / 3);
  double worst_c = 0, worst_axis = 0, worst_icp = 0, worst_hole_c = 0;
  std::vector<std::vector<double>> symmetries;
  for (const auto& p : parts) symmetries.push_back(SelfSymmetries(testing::Offset(p.outline, 0.00225)));
  for (int it = 0; it < n; ++it) {
    Rng rng = Rng::ForIteration(43, it);
    Rng lr = rng.Derive("layout"), nr = rng.Derive("noise");
    const Layout layout = RandomLayout(parts, lr, 0.0, 0.3, 0.0, -0.3);
    NoiseOptions noise;
    noise.enabled = true;
    for (size_t i = 0; i < parts.size(); ++i) {
      const auto& pl = layout.parts[i];
      const auto& ph = layout.pockets[i];
      const double top = parts[i].height_m;
      const Pose X_p = LookDown(pl.x, pl.y, top + 0.60, 0.3);
      const Pose X_h = LookDown(ph.x, ph.y, layout.box_top_z + 0.60, -0.5);
      const PosedFrame fp = Render(BuildScene(parts, layout, 0.00225, true, &X_p), X_p, noise, nr);
      const PosedFrame fh = Render(BuildScene(parts, layout, 0.00225, true, &X_h), X_h, noise, nr);
      auto sink = (it == 0 && (i == 3 || i == 6)) ? Sink("close_" + parts[i].name) : nullptr;
      const auto od = pipe.Detect(fp, ViewKind::kObjects, sink.get()).detections;
      const auto hd = pipe.Detect(fh, ViewKind::kHoles, sink.get()).detections;
      // The part under the camera: the detection nearest to the image centre.
      auto central = [](const std::vector<Detection>& v, const PosedFrame& f) -> const Detection* {
        const Detection* best = nullptr;
        double bd = 1e9;
        for (const auto& d : v) {
          const double e = std::hypot(d.centroid_px.x - f.frame.K.cx, d.centroid_px.y - f.frame.K.cy);
          if (e < bd) {
            bd = e;
            best = &d;
          }
        }
        return best;
      };
      const Detection* o = central(od, fp);
      const Detection* h = central(hd, fh);
      ASSERT_NE(o, nullptr) << parts[i].name;
      ASSERT_NE(h, nullptr) << parts[i].name;
      const double ce = std::hypot(o->centroid_W.x() - pl.x, o->centroid_W.y() - pl.y);
      const double he = std::hypot(h->centroid_W.x() - ph.x, h->centroid_W.y() - ph.y);
      EXPECT_LT(ce, 0.0015) << parts[i].name;
      std::printf("%s: centroid error %.2f mm, pocket %.2f mm\n", parts[i].name.c_str(), ce * 1000,
                  he * 1000);
      EXPECT_LT(he, 0.0015) << parts[i].name << " pocket";
      EXPECT_NEAR(o->centroid_W.z(), top, 0.003) << parts[i].name;
      worst_c = std::max(worst_c, ce);
      worst_hole_c = std::max(worst_hole_c, he);
      if (parts[i].elongated) {
        const testing::Ring placed = testing::Transform(parts[i].outline, pl.x, pl.y, pl.yaw);
        const Axis truth = Pca().Compute(std::vector<Eigen::Vector2d>(placed.begin(), placed.end()));
        ASSERT_TRUE(o->has_axis) << parts[i].name;
        double e = std::abs(WrapPi(2 * (o->angle_rad - truth.angle_rad))) / 2;
        EXPECT_LT(e, 2 * M_PI / 180) << parts[i].name;
        worst_axis = std::max(worst_axis, e);
      }
      const IcpResult r = pipe.HoleRotation(*o, *h, IcpMode::kRobust, sink.get());
      std::printf("%s: icp %.2f deg rms %.2f mm spread %.2f mm%s\n", parts[i].name.c_str(),
                  r.angle_rad * 180 / M_PI, r.rms_m * 1000, r.spread_m * 1000,
                  r.symmetric ? " symmetric" : "");
      if (parts[i].round) {
        EXPECT_TRUE(r.symmetric) << parts[i].name;
        EXPECT_EQ(r.angle_rad, 0.0);
        continue;
      }
      EXPECT_FALSE(r.symmetric) << parts[i].name;
      const double truth = WrapPi(ph.yaw - pl.yaw);
      double e = 1e9;
      for (double s : symmetries[i]) {
        e = std::min(e, std::abs(WrapPi(r.angle_rad - truth - s)));
      }
      EXPECT_LT(e, 1.5 * M_PI / 180) << parts[i].name << " rms " << r.rms_m;
      worst_icp = std::max(worst_icp, e);
    }
  }
  std::printf("close view: centroid worst %.2f mm (pocket %.2f mm), axis worst %.2f deg, "
              "ICP robust worst %.2f deg\n",
              worst_c * 1000, worst_hole_c * 1000, worst_axis * 180 / M_PI, worst_icp * 180 / M_PI);
}

// A hexagon with an off-centre square through-hole and its pocket with the pin, in close views
// with noise: the outer outline fits at six turns; the detections' inner outlines (the table
// through the hole, the pin) make robust ICP find the one turn the pin lets in.
TEST(PipelineTest, HoledHexagonTurnsToItsPin) {
  testing::Ring hex;
  for (int k = 0; k < 6; ++k) hex.emplace_back(0.035 * std::cos(k * M_PI / 3), 0.035 * std::sin(k * M_PI / 3));
  const testing::Ring hole{{0, -0.009}, {0.018, -0.009}, {0.018, 0.009}, {0, 0.009}};
  const Pipeline pipe;
  Rng rng(7);
  NoiseOptions noise;
  noise.enabled = true;
  for (double deg : {67.0, 131.0, -100.0, 183.0}) {
    const double a = deg * M_PI / 180, yaw = 0.3;
    testing::Scene s;
    s.prisms.push_back({{{-0.8, -0.6}, {0.8, -0.6}, {0.8, 0.6}, {-0.8, 0.6}}, {}, -0.05, 0.0});
    s.prisms.push_back({testing::Transform(hex, 0.1, -0.2, yaw),
                        {testing::Transform(hole, 0.1, -0.2, yaw)}, 0.0, 0.03});
    const testing::Ring pocket = testing::Transform(testing::Offset(hex, 0.00225), 0.3, 0.2, yaw + a);
    s.prisms.push_back({testing::Transform({{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}},
                                           0.3, 0.2, 0.0),
                        {pocket}, 0.0, 0.03});
    s.prisms.push_back({pocket, {}, 0.0, 0.0135});
    s.prisms.push_back(
        {testing::Transform(testing::Offset(hole, -0.00225), 0.3, 0.2, yaw + a), {}, 0.0, 0.03});
    const Pose X_p = LookDown(0.1, -0.2, 0.66), X_h = LookDown(0.3, 0.2, 0.66);
    const auto od = pipe.Detect(Render(s, X_p, noise, rng), ViewKind::kObjects).detections;
    const auto hd = pipe.Detect(Render(s, X_h, noise, rng), ViewKind::kHoles).detections;
    ASSERT_EQ(od.size(), 1u) << deg;
    ASSERT_EQ(hd.size(), 1u) << deg;
    EXPECT_EQ(od[0].inner_W.size(), 1u) << deg;
    EXPECT_EQ(hd[0].inner_W.size(), 1u) << deg;
    const IcpResult r = pipe.HoleRotation(od[0], hd[0], IcpMode::kRobust);
    EXPECT_GT(r.inner_points, 0) << deg;
    EXPECT_NEAR(WrapPi(r.angle_rad - a), 0, 1.5 * M_PI / 180) << deg;
  }
}

TEST(PipelineTest, RejectsAFrameOfTheWrongSize) {
  PosedFrame f;
  f.frame.K.width = 640;
  f.frame.K.height = 480;
  f.frame.K.fx = f.frame.K.fy = 500;
  f.frame.depth_mm.assign(10, 700);
  EXPECT_THROW(Pipeline().Detect(f, ViewKind::kObjects), InputError);
}

TEST(PipelineTest, NothingToSeeGivesNoDetections) {
  testing::Scene table;
  table.prisms.push_back({{{-0.8, -0.6}, {0.8, -0.6}, {0.8, 0.6}, {-0.8, 0.6}}, {}, -0.05, 0.0});
  Rng rng(1);
  NoiseOptions noise;
  noise.enabled = true;
  const PosedFrame f = Render(table, LookDown(0, 0, 0.9), noise, rng);
  const auto r = Pipeline().DetectBoth(f);
  EXPECT_TRUE(r.detections.empty());
}

TEST(PipelineTest, ParamsFromSectionRejectUnknownKeys) {
  ParamSet s("scene.yaml: vision");
  s.Set("near_cut_m", "0.5");
  s.Set("match_mode", "paper");
  const VisionParams p = VisionParams::FromParamSet(s);
  EXPECT_DOUBLE_EQ(p.range.near_cut_m, 0.5);
  EXPECT_EQ(p.match_mode, MatchMode::kPaper);
  s.Set("near_cut", "0.5");
  EXPECT_THROW(VisionParams::FromParamSet(s), InputError);
  ParamSet bad("scene.yaml: vision");
  bad.Set("icp_mode", "clever");
  EXPECT_THROW(VisionParams::FromParamSet(bad), InputError);
}

}  // namespace
}  // namespace kittwin::vision
