// The statistics on frames of the paper cell rendered by the project's own synthetic
// Carmine (render + sensor model, noise on, arm and gripper placed by IK, as `kittwin render`):
// 50 random layouts (benchmark iterations 0-49 of scenes/paper_cell.yaml): all 7 parts and all
// 7 pockets detected with nothing spurious, matching correct in `paper` and `global` modes; from
// close top views (camera straight above each overview detection with the overview's yaw, as
// the task moves there, 0.60 m above the detected top and 0.62 m above the table): centroid, PCA
// axis and robust ICP rotation against the truth. Truth is used for scoring only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <unistd.h>
#include <opencv2/core/utility.hpp>

#include "common/rng.h"
#include "sim/sim_camera.h"
#include "render/renderer.h"
#include "render/sensor_model.h"
#include "scene/layout.h"
#include "scene/scene.h"
#include "frame_format/frame_folder.h"
#include "vision/icp.h"
#include "vision/pipeline.h"

namespace kittwin::vision {
namespace {

double WrapPi(double a) { return std::remainder(a, 2 * M_PI); }

class Cell {
 public:
  // KITTWIN_VISION_SET="key=value,key=value" overrides vision: keys (for tuning by hand).
  static ParamSet Section(ParamSet s) {
    if (const char* set = std::getenv("KITTWIN_VISION_SET")) {
      std::string all = set;
      size_t pos = 0;
      while (pos < all.size()) {
        const size_t end = std::min(all.find(',', pos), all.size());
        const std::string kv = all.substr(pos, end - pos);
        const size_t eq = kv.find('=');
        if (eq != std::string::npos) s.Set(kv.substr(0, eq), kv.substr(eq + 1), "KITTWIN_VISION_SET");
        pos = end + 1;
      }
    }
    return s;
  }
  Cell()
      : scene_(scene::LoadScene("scenes/paper_cell.yaml")),
        params_(VisionParams::FromParamSet(Section(scene_.vision))) {
    spec_.min_range_m = scene_.camera.min_range_m;
    spec_.max_range_m = scene_.camera.max_range_m;
    spec_.baseline_m = scene_.camera.baseline_m;
    spec_.noise = true;
    spec_.quantization = scene_.camera.noise.quantization;
    spec_.axial = scene_.camera.noise.axial;
    spec_.lateral = scene_.camera.noise.lateral;
    spec_.shadows = scene_.camera.noise.shadows;
  }
  const scene::Scene& scene() const { return scene_; }
  const VisionParams& params() const { return params_; }
  scene::Layout LayoutOf(uint64_t n) const {
    Rng r = Rng::ForIteration(scene_.seed, n).Derive("layout");
    return scene::SampleLayout(scene_, r);
  }
  PosedFrame Capture(const scene::Layout& layout, const Pose& X_WC, Rng& rng) {
    const auto cell = sim::PlaceCameraInCell(scene_, layout, X_WC, /*with_arm=*/true);
    const auto meshes = sim::PosedMeshes(*cell.world);
    const render::SensorModel model(spec_);
    PosedFrame f;
    f.X_WC = X_WC;
    f.frame = render::CaptureCarmine(renderer_, model, meshes, X_WC, scene_.camera.K, rng);
    return f;
  }

 private:
  scene::Scene scene_;
  VisionParams params_;
  render::SensorSpec spec_;
  render::Renderer renderer_;
};

Cell& TheCell() {
  static Cell c;
  return c;
}

int Layouts(int fallback) {
  const char* n = std::getenv("KITTWIN_VISION_LAYOUTS");
  return n ? std::max(1, std::atoi(n)) : fallback;
}

std::unique_ptr<DebugSink> Sink(const std::string& sub) {
  const char* dbg = std::getenv("KITTWIN_VISION_DEBUG_DIR");
  if (!dbg) return nullptr;
  return std::make_unique<DebugSink>(std::filesystem::path(dbg) / sub);
}

// Truth index (part number) of the nearest truth position within 15 mm, or -1.
int Nearest(const Detection& d, const std::vector<Eigen::Vector2d>& truth) {
  int best = -1;
  double bd = 0.015;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double e = (d.centroid_W.head<2>() - truth[i]).norm();
    if (e < bd) {
      bd = e;
      best = static_cast<int>(i);
    }
  }
  return best;
}

struct Truth {
  std::vector<Eigen::Vector2d> parts, pockets;  // by part index
  std::vector<Pose> X_WP, X_WH;
};

Truth TruthOf(const scene::Scene& s, const scene::Layout& l) {
  Truth t;
  t.X_WP = l.X_WP;
  t.X_WH.resize(s.parts.size());
  t.pockets.resize(s.parts.size());
  for (const auto& p : l.X_WP) t.parts.push_back(p.translation().head<2>());
  for (size_t i = 0; i < s.parts.size(); ++i) {
    t.X_WH[i] = scene::PocketPoseInWorld(s, l, static_cast<int>(i));
    t.pockets[i] = t.X_WH[i].translation().head<2>();
  }
  return t;
}

TEST(RenderedFramesTest, OverviewsOfFiftyLayouts) {
  Cell& cell = TheCell();
  const auto& s = cell.scene();
  const Pipeline pipe(cell.params());
  const scene::View* po = s.FindView("parts_overview");
  const scene::View* bo = s.FindView("box_overview");
  ASSERT_TRUE(po && bo);
  const int n = Layouts(50);
  const size_t k = s.parts.size();
  int complete = 0, paper_ok = 0, global_ok = 0, total = 0, spurious = 0;
  for (int it = 0; it < n; ++it) {
    const scene::Layout l = cell.LayoutOf(it);
    const Truth t = TruthOf(s, l);
    Rng sensor = Rng::ForIteration(s.seed, it).Derive("sensor");
    const PosedFrame fo = cell.Capture(l, po->X_WC, sensor);
    const PosedFrame fb = cell.Capture(l, bo->X_WC, sensor);
    auto sink = it < 2 ? Sink("overview_" + std::to_string(it)) : nullptr;
    const auto objects = pipe.Detect(fo, ViewKind::kObjects, sink.get()).detections;
    const auto holes = pipe.Detect(fb, ViewKind::kHoles, sink.get(), 100).detections;
    std::vector<int> op, hp;
    std::vector<int> seen_o(k, 0), seen_h(k, 0);
    for (const auto& d : objects) {
      op.push_back(Nearest(d, t.parts));
      if (op.back() < 0) ++spurious; else ++seen_o[op.back()];
    }
    for (const auto& d : holes) {
      hp.push_back(Nearest(d, t.pockets));
      if (hp.back() < 0) ++spurious; else ++seen_h[hp.back()];
    }
    bool ok = objects.size() == k && holes.size() == k;
    for (size_t i = 0; i < k; ++i) ok = ok && seen_o[i] == 1 && seen_h[i] == 1;
    complete += ok;
    EXPECT_TRUE(ok) << "layout " << it << ": " << objects.size() << " objects, " << holes.size()
                    << " holes";
    for (MatchMode mode : {MatchMode::kPaper, MatchMode::kGlobal}) {
      const auto m = pipe.Match(objects, holes, mode, mode == MatchMode::kGlobal ? sink.get() : nullptr);
      for (const auto& mt : m.matches) {
        const int o = op[mt.object], h = hp[mt.hole - 100];
        if (o >= 0 && o == h) ++(mode == MatchMode::kPaper ? paper_ok : global_ok);
        if (o != h && std::getenv("KITTWIN_VISION_VERBOSE")) {
          for (const auto& pc : m.pairs) {
            if (pc.object != mt.object) continue;
            const int ph = hp[pc.hole - 100];
            if (pc.hole == mt.hole || ph == o)
              std::printf("  %s: object %s pair hole of %s hu %.4f ratio %.3f ok %d cost %.3f\n",
                          ToString(mode), s.parts[o].name.c_str(), s.parts[ph].name.c_str(),
                          pc.hu_distance, pc.area_ratio, pc.area_ok, pc.cost);
          }
        }
      }
    }
    total += static_cast<int>(k);
  }
  std::printf("rendered overviews, %d layouts: all 7+7 detected in %d (%.1f%%), spurious %d; "
              "matching paper %d/%d (%.2f%%), global %d/%d (%.2f%%)\n",
              n, complete, 100.0 * complete / n, spurious, paper_ok, total, 100.0 * paper_ok / total,
              global_ok, total, 100.0 * global_ok / total);
  EXPECT_GE(complete, 0.99 * n);
  EXPECT_EQ(spurious, 0);
  EXPECT_GE(paper_ok, 0.95 * total);
  EXPECT_GE(global_ok, 0.99 * total);
}

// Rotations (about the centroid) that map a pocket outline onto itself within 0.3 mm RMS.
std::vector<double> Symmetries(const geometry::Ring& ring) {
  std::vector<Eigen::Vector2d> poly(ring.begin(), ring.end());
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  const auto pts0 = ResampleClosed(poly, 0.001);
  for (const auto& p : pts0) c += p;
  c /= static_cast<double>(pts0.size());
  for (auto& p : poly) p -= c;
  const auto pts = ResampleClosed(poly, 0.001);
  const auto dense = ResampleClosed(poly, 0.0001);
  std::vector<double> out;
  for (int a10 = 0; a10 < 3600; a10 += 5) {
    const double a = a10 * M_PI / 1800;
    const Eigen::Rotation2Dd R(a);
    double sum = 0;
    for (const auto& p : pts) {
      double best = 1e9;
      const Eigen::Vector2d q = R * p;
      for (const auto& r : dense) best = std::min(best, (q - r).squaredNorm());
      sum += best;
    }
    if (std::sqrt(sum / pts.size()) < 0.0003) out.push_back(WrapPi(a));
  }
  return out;
}

const Detection* Central(const std::vector<Detection>& v, const PosedFrame& f) {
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
}

TEST(RenderedFramesTest, CloseTopViews) {
  Cell& cell = TheCell();
  const auto& s = cell.scene();
  const Pipeline pipe(cell.params());
  const scene::View* po = s.FindView("parts_overview");
  const scene::View* bo = s.FindView("box_overview");
  // KITTWIN_VISION_CLOSE_LAYOUTS=N checks N layouts (default 3).
  const char* nc = std::getenv("KITTWIN_VISION_CLOSE_LAYOUTS");
  const int n = nc ? std::max(1, std::atoi(nc))
                   : (Layouts(50) >= 50 ? 3 : std::max(1, Layouts(50) / 10));
  std::vector<std::vector<double>> sym(s.parts.size());
  std::vector<const scene::Pocket*> pocket(s.parts.size(), nullptr);
  for (const auto& p : s.box.pockets) {
    sym.at(p.part) = Symmetries(p.outline.outer);
    pocket.at(p.part) = &p;
  }
  double worst_c = 0, worst_axis = 0, worst_icp = 0;
  int checked_axes = 0, checked_icp = 0;
  for (int it = 0; it < n; ++it) {
    const scene::Layout l = cell.LayoutOf(it);
    const Truth t = TruthOf(s, l);
    Rng sensor = Rng::ForIteration(s.seed, it).Derive("sensor");
    const auto objects = pipe.Detect(cell.Capture(l, po->X_WC, sensor), ViewKind::kObjects).detections;
    const auto holes = pipe.Detect(cell.Capture(l, bo->X_WC, sensor), ViewKind::kHoles).detections;
    for (size_t i = 0; i < s.parts.size(); ++i) {
      // The overview detections of part i and its pocket (the truth only picks which is which).
      const Detection* od = nullptr;
      const Detection* hd = nullptr;
      for (const auto& d : objects)
        if (Nearest(d, t.parts) == static_cast<int>(i)) od = &d;
      for (const auto& d : holes)
        if (Nearest(d, t.pockets) == static_cast<int>(i)) hd = &d;
      ASSERT_TRUE(od && hd) << s.parts[i].name;
      // The second look, as the task moves there: straight above the detection, looking down
      // with the overview's yaw (the arm keeps its wrist orientation, so no link enters the
      // view), 0.60 m above the detected top / pocket plate and 0.62 m above the table
      // (strategy close_look_height_m: the part tops are then 0.58-0.60 m from the sensor).
      for (const bool above_table : {false, true}) {
      const double zo = above_table ? s.table_top_z() + 0.62 : od->plane_z_W + 0.60;
      const double zh = above_table ? s.table_top_z() + 0.62 : hd->plane_z_W + 0.60;
      Pose X_p = Pose::Identity(), X_h = Pose::Identity();
      X_p.linear() = po->X_WC.linear();
      X_p.translation() = Eigen::Vector3d(od->centroid_W.x(), od->centroid_W.y(), zo);
      X_h.linear() = bo->X_WC.linear();
      X_h.translation() = Eigen::Vector3d(hd->centroid_W.x(), hd->centroid_W.y(), zh);
      const std::string look = above_table ? " (0.62 m above the table)" : " (0.60 m above)";
      const PosedFrame fp = cell.Capture(l, X_p, sensor);
      const PosedFrame fh = cell.Capture(l, X_h, sensor);
      auto sink = it == 0 ? Sink("close_" + s.parts[i].name + (above_table ? "_task" : "")) : nullptr;
      const auto cp = pipe.Detect(fp, ViewKind::kObjects, sink.get()).detections;
      const auto ch = pipe.Detect(fh, ViewKind::kHoles, sink.get(), 100).detections;
      const Detection* o = Central(cp, fp);
      const Detection* h = Central(ch, fh);
      ASSERT_TRUE(o && h) << s.parts[i].name << look;
      const double ce = (o->centroid_W.head<2>() - t.parts[i]).norm();
      EXPECT_LT(ce, 0.0015) << s.parts[i].name << " layout " << it << look;
      worst_c = std::max(worst_c, ce);
      if (std::getenv("KITTWIN_VISION_VERBOSE"))
        std::printf("  layout %d %s%s: centroid %.2f mm\n", it, s.parts[i].name.c_str(), look.c_str(), ce * 1000);
      // PCA axis of elongated parts against the truth footprint's axis.
      std::vector<Eigen::Vector2d> fpW;
      for (const auto& p : s.parts[i].footprint.outer) fpW.push_back((t.X_WP[i] * Eigen::Vector3d(p.x(), p.y(), 0)).head<2>());
      const Axis truth_axis = Pca().Compute(fpW);
      if (truth_axis.ratio < 0.5) {
        ASSERT_TRUE(o->has_axis) << s.parts[i].name << look;
        const double e = std::abs(std::remainder(o->angle_rad - truth_axis.angle_rad, M_PI));
        EXPECT_LT(e, 2 * M_PI / 180) << s.parts[i].name << " layout " << it << look;
        worst_axis = std::max(worst_axis, e);
        ++checked_axes;
      }
      const IcpResult r = pipe.HoleRotation(*o, *h, IcpMode::kRobust, sink.get());
      if (s.parts[i].rotationally_symmetric) {
        EXPECT_TRUE(r.symmetric) << s.parts[i].name << look;
        EXPECT_EQ(r.angle_rad, 0.0);
        continue;
      }
      const double truth = WrapPi(Yaw(t.X_WH[i] * pocket[i]->X_HP) - Yaw(t.X_WP[i]));
      double e = 1e9;
      for (double a : sym[i]) e = std::min(e, std::abs(WrapPi(r.angle_rad - truth - a)));
      EXPECT_LT(e, 1.5 * M_PI / 180) << s.parts[i].name << " layout " << it << look << " rms "
                                     << r.rms_m;
      worst_icp = std::max(worst_icp, e);
      ++checked_icp;
      }
    }
  }
  std::printf("rendered close views, %d layouts: centroid worst %.2f mm; PCA worst %.2f deg (%d "
              "elongated); ICP robust worst %.2f deg (%d)\n",
              n, worst_c * 1000, worst_axis * 180 / M_PI, checked_axes, worst_icp * 180 / M_PI,
              checked_icp);
}

// Determinism: one frame gives the same detections (outlines, centroids, rejections) every
// time, in any order of frames, with OpenCV's thread pool or one thread, and after a round trip
// through the recorded-frame files (what `kittwin vision` replays). Different noise draws of one
// view (the task's look and look again) all find the part.
TEST(RenderedFramesTest, SameFrameSameDetections) {
  Cell& cell = TheCell();
  const auto& s = cell.scene();
  const Pipeline pipe(cell.params());
  const scene::Layout l = cell.LayoutOf(0);
  const Truth t = TruthOf(s, l);
  const scene::View* po = s.FindView("parts_overview");
  ASSERT_TRUE(po);
  Rng sensor = Rng::ForIteration(s.seed, 0).Derive("sensor");
  std::vector<PosedFrame> frames = {cell.Capture(l, po->X_WC, sensor)};
  for (size_t i = 0; i < s.parts.size(); ++i) {
    Pose X = po->X_WC;
    X.translation() = Eigen::Vector3d(t.parts[i].x(), t.parts[i].y(), s.table_top_z() + 0.62);
    frames.push_back(cell.Capture(l, X, sensor));
  }
  auto key = [](const DetectionResult& r) {
    std::ostringstream ss;
    ss.precision(17);
    for (const auto& d : r.detections) {
      ss << d.id << " " << d.centroid_W.transpose() << " " << d.area_m2 << " " << d.angle_rad;
      for (const auto& p : d.contour) ss << " " << p.x << "," << p.y;
      ss << "\n";
    }
    for (const auto& j : r.rejected) ss << j.rule << " " << j.detail << " " << j.contour.size() << "\n";
    return ss.str();
  };
  std::vector<std::string> first;
  for (const auto& f : frames) first.push_back(key(pipe.Detect(f, ViewKind::kObjects)));
  const int threads = cv::getNumThreads();
  for (int round = 0; round < 3; ++round) {
    cv::setNumThreads(round == 1 ? 1 : threads);
    for (size_t k = frames.size(); k-- > 0;) {
      EXPECT_EQ(key(pipe.Detect(frames[k], ViewKind::kObjects)), first[k]) << "frame " << k << " round " << round;
    }
  }
  cv::setNumThreads(threads);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kittwin_vision_determinism_" + std::to_string(::getpid()));
  frame_format::WriteFrameFolder(dir, frames[3]);
  const PosedFrame back = frame_format::ReadPosedFrame(dir / "depth.png", dir / "camera.json");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(key(pipe.Detect(back, ViewKind::kObjects)), first[3]);
  // Fresh noise, same poses: every close look still finds its part within 1.5 mm.
  for (int draw = 0; draw < 3; ++draw) {
    for (size_t i = 0; i < s.parts.size(); ++i) {
      const PosedFrame f = cell.Capture(l, frames[i + 1].X_WC, sensor);
      const auto det = pipe.Detect(f, ViewKind::kObjects).detections;
      const Detection* o = Central(det, f);
      ASSERT_TRUE(o) << s.parts[i].name << " draw " << draw;
      EXPECT_LT((o->centroid_W.head<2>() - t.parts[i]).norm(), 0.0015)
          << s.parts[i].name << " draw " << draw;
    }
  }
}

}  // namespace
}  // namespace kittwin::vision
