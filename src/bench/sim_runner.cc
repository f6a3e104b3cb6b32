#include "bench/sim_runner.h"

#include <chrono>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "bench/cell_from_scene.h"
#include "bench/scoring.h"
#include "common/error.h"
#include "common/file_io.h"
#include "common/log.h"
#include "geometry/polygon_ops.h"
#include "sim/sim_camera.h"
#include "sim/sim_cell.h"
#include "render/renderer.h"
#include "robot/urdf_loader.h"
#include "scene/layout.h"
#include "task/kitting_task.h"
#include "task/planning_motion.h"
#include "task/vision_perception.h"
#include "vision/debug_draw.h"

namespace kittwin::bench {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

RunInfo RunInfoForScene(const scene::Scene& scene, const std::string& scene_arg, uint64_t seed,
                        const std::string& strategy, int iterations) {
  RunInfo info;
  info.scene = scene_arg;
  info.scene_name = scene.name;
  info.seed = seed;
  info.strategy = strategy;
  info.iterations = iterations;
  for (const auto& p : scene.parts) info.part_names.push_back(p.name);
  return info;
}

namespace {

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Wall-clock accounting of the ports (timing only, never a decision).
template <typename F>
auto Timed(double& t, F f) {
  const auto t0 = Clock::now();
  auto r = f();
  t += Since(t0);
  return r;
}
struct StageTimes {
  double render = 0, vision = 0, planning = 0;
};

class TimedCamera : public hw::RgbdCamera {
 public:
  TimedCamera(hw::RgbdCamera& inner, double& t) : inner_(inner), t_(t) {}

 protected:
  CameraIntrinsics DoIntrinsics() override { return inner_.Intrinsics(); }
  DepthFrame DoCapture() override {
    const auto t0 = Clock::now();
    DepthFrame f = inner_.Capture();
    t_ += Since(t0);
    return f;
  }

 private:
  hw::RgbdCamera& inner_;
  double& t_;
};

class TimedPerception : public task::Perception {
 public:
  TimedPerception(task::Perception& inner, double& t) : inner_(inner), t_(t) {}
  std::vector<task::Blob> Objects(const PosedFrame& f) override {
    return Timed(t_, [&] { return inner_.Objects(f); });
  }
  std::vector<task::Blob> Holes(const PosedFrame& f) override {
    return Timed(t_, [&] { return inner_.Holes(f); });
  }
  std::vector<int> Match(const std::vector<task::Blob>& o, const std::vector<task::Blob>& h,
                         bool global) override {
    return Timed(t_, [&] { return inner_.Match(o, h, global); });
  }
  std::optional<double> PrincipalAngle(const task::Blob& b) override {
    return Timed(t_, [&] { return inner_.PrincipalAngle(b); });
  }
  double HoleRotation(const task::Blob& o, const task::Blob& h, bool robust) override {
    return Timed(t_, [&] { return inner_.HoleRotation(o, h, robust); });
  }

 private:
  task::Perception& inner_;
  double& t_;
};

class TimedMotion : public task::Motion {
 public:
  TimedMotion(task::Motion& inner, double& t) : inner_(inner), t_(t) {}
  task::MotionPlan PlanTo(const robot::JointVector& q, const Pose& X, uint64_t seed) override {
    return Timed(t_, [&] { return inner_.PlanTo(q, X, seed); });
  }
  task::MotionPlan PlanLine(const robot::JointVector& q, const Pose& X) override {
    return Timed(t_, [&] { return inner_.PlanLine(q, X); });
  }
  bool Check(const robot::JointTrajectory& t) override {
    return Timed(t_, [&] { return inner_.Check(t); });
  }
  void SetObstacles(const std::vector<task::PerceivedObstacle>& o) override {
    Timed(t_, [&] {
      inner_.SetObstacles(o);
      return 0;
    });
  }
  void SetHeld(const std::optional<task::PerceivedObstacle>& h, const Pose& X) override {
    Timed(t_, [&] {
      inner_.SetHeld(h, X);
      return 0;
    });
  }
  void SetFingerPosition(int position) override { inner_.SetFingerPosition(position); }
  void SetFingerMode(robot::GripperMode mode) override { inner_.SetFingerMode(mode); }
  double FingerReach(int from, int to) override { return inner_.FingerReach(from, to); }
  bool IsFree(const Pose& X_WF) override {
    return Timed(t_, [&] { return inner_.IsFree(X_WF); });
  }

 private:
  task::Motion& inner_;
  double& t_;
};

cv::Mat ColourBgr(const DepthFrame& f) {
  if (f.rgb.size() != static_cast<size_t>(f.K.width) * f.K.height * 3) {
    cv::Mat depth(f.K.height, f.K.width, CV_16UC1, const_cast<uint16_t*>(f.depth_mm.data()));
    return vision::DepthPicture(depth.clone());
  }
  cv::Mat rgb(f.K.height, f.K.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Scores attempts as they end and keeps the pictures.
class Scorer : public task::TaskObserver {
 public:
  Scorer(const scene::Scene& scene, physics::World& world, AttemptSink& sink,
         const vision::Pipeline& pipeline, fs::path run_dir, fs::path picture_dir, bool every)
      : scene_(scene),
        world_(world),
        sink_(sink),
        pipeline_(pipeline),
        run_dir_(std::move(run_dir)),
        picture_dir_(std::move(picture_dir)),
        every_(every) {
    for (int i = 0; i < world.num_parts(); ++i) start_.push_back(world.TruePartPose(i));
  }
  std::vector<std::string> pictures;
  std::optional<PosedFrame> box_frame;
  std::function<double()> wall_of_attempt;
  std::function<double()> sim_now;
  double attempt_t0_wall = 0;

  void OnFrame(const std::string& step, const PosedFrame& f) override {
    if (step == "box_overview") box_frame = f;
    if (picture_dir_.empty()) return;
    if (step == "parts_overview") parts_frame_ = f;
    if (step == "box_overview") box_frame_ = f;
    if (every_) {
      char name[64];
      std::snprintf(name, sizeof(name), "%03d_%s.png", frame_count_++, step.c_str());
      // The detections (green) and rejected candidates with their rule (red) of what the task saw.
      cv::Mat bgr = ColourBgr(f.frame);
      const vision::ViewKind kind = step.find("hole") != std::string::npos || step == "box_overview"
                                        ? vision::ViewKind::kHoles
                                        : vision::ViewKind::kObjects;
      const vision::DetectionResult r = pipeline_.Detect(f, kind);
      vision::DrawDetections(bgr, r.detections, r.rejected);
      Save(bgr, name);
    }
  }
  void OnEvent(task::TaskEvent e, const task::AttemptReport& a) override {
    if (e == task::TaskEvent::kOverviewsDone) {
      DrawOverviews();
      return;
    }
    const int part = PartOf(a);
    if (part < 0) return;
    const Eigen::Vector2d xy = world_.TruePartPose(part).translation().head<2>();
    if (e == task::TaskEvent::kFirstReleaseDone || e == task::TaskEvent::kFinalGraspClosed) {
      // The rotation the place needs, from the truth: pocket (ideal part pose) yaw - part yaw.
      const int pocket = scene::PocketOfPart(scene_, part);
      if (pocket >= 0) {
        const Pose X_WPi = world_.TruePocketPose(pocket) * scene_.box.pockets[pocket].X_HP;
        const Eigen::Matrix3d R = world_.TruePartPose(part).linear();
        const double need = std::remainder(
            std::atan2(X_WPi(1, 0), X_WPi(0, 0)) - std::atan2(R(1, 0), R(0, 0)), 2 * M_PI);
        KITTWIN_LOG(kDebug,
                    "truth: " << scene_.parts[part].name << " needs a turn of " << need * 180 / M_PI
                              << " deg "
                              << (e == task::TaskEvent::kFinalGraspClosed ? "in the hand"
                                                                          : "on the table"));
      }
    }
    // How the part moved in the hand between the final grasp and the release: the slip that no
    // look of the task can see.
    const int tool = world_.FindLink("tool_point");
    if (e == task::TaskEvent::kFinalGraspClosed && tool >= 0) {
      X_TP_grasp_ = world_.LinkPose(tool).inverse() * world_.TruePartPose(part);
    } else if (e == task::TaskEvent::kBeforeRelease && tool >= 0 && X_TP_grasp_) {
      const Pose X_TP = world_.LinkPose(tool).inverse() * world_.TruePartPose(part);
      const Eigen::Vector3d d = (X_TP.translation() - X_TP_grasp_->translation()) * 1e3;
      const Eigen::Matrix3d R = X_TP_grasp_->linear().transpose() * X_TP.linear();
      KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " moved in the hand by ("
                                    << d.transpose() << ") mm, turned "
                                    << std::atan2(R(1, 0), R(0, 0)) * 180 / M_PI
                                    << " deg about the tool axis, before the release");
      X_TP_grasp_.reset();
      // Where it hangs over its own pocket (the ideal seated pose's xy and yaw) before letting go.
      if (const int pocket = scene::PocketOfPart(scene_, part); pocket >= 0) {
        const Pose X_WPi = world_.TruePocketPose(pocket) * scene_.box.pockets[pocket].X_HP;
        const Pose X_WP = world_.TruePartPose(part);
        const Eigen::Vector2d off = (X_WP.translation() - X_WPi.translation()).head<2>() * 1e3;
        const double turn = std::remainder(
            std::atan2(X_WP(1, 0), X_WP(0, 0)) - std::atan2(X_WPi(1, 0), X_WPi(0, 0)), 2 * M_PI);
        const Eigen::Vector2d aim = (a.place_aim_W - X_WPi.translation().head<2>()) * 1e3;
        const Eigen::Vector2d tool_off =
            (world_.LinkPose(tool).translation().head<2>() - a.place_target_W) * 1e3;
        KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " hangs off its pocket by ("
                                      << off.transpose() << ") mm, turned " << turn * 180 / M_PI
                                      << " deg, before the release; aimed at (" << aim.transpose()
                                      << ") mm off the pocket, tool (" << tool_off.transpose()
                                      << ") mm off its target");
      }
    }
    if (e == task::TaskEvent::kFinalGraspClosed || e == task::TaskEvent::kReleased ||
        e == task::TaskEvent::kBeforeRelease) {
      KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " at "
                                    << world_.TruePartPose(part).translation().transpose()
                                    << (e == task::TaskEvent::kReleased        ? " when released"
                                        : e == task::TaskEvent::kBeforeRelease ? " before the release"
                                                                               : " when grasped"));
    }
    if (e == task::TaskEvent::kBeforeFirstGrasp) {
      prev_ = xy;
      slip_true_.reset();
    } else if (e == task::TaskEvent::kFirstReleaseDone || e == task::TaskEvent::kGraspClosed) {
      // The centroid of the footprint (the camera's centroid), not the body origin.
      const Pose X_WP = world_.TruePartPose(part);
      const Eigen::Vector2d c = geometry::Centroid(scene_.parts[part].footprint);
      const Eigen::Matrix3d R = X_WP.linear();
      KITTWIN_LOG(
          kDebug,
          "truth: " << scene_.parts[part].name << " centroid at "
                    << (X_WP * Eigen::Vector3d(c.x(), c.y(), 0)).head<2>().transpose() << " yaw "
                    << std::atan2(R(1, 0), R(0, 0)) * 180 / M_PI
                    << (e == task::TaskEvent::kGraspClosed ? " held" : " after the release"));
      if (e == task::TaskEvent::kGraspClosed) return;
      slip_true_ = xy - prev_;
      prev_ = xy;
    }
  }
  void OnAttempt(const task::AttemptReport& a) override {
    AttemptRecord r;
    r.part = PartOf(a);
    if (r.part < 0) r.part = 0;  // nothing near the detection: scored as the first part's miss
    r.part_name = scene_.parts[r.part].name;
    r.hole = HoleOf(a);
    r.match_correct = r.hole >= 0 && r.hole == r.part;
    r.planner = a.status == task::AttemptStatus::kPlanner ? task::ToString(a.planner) : "solved";
    r.replans = a.replans;
    r.grasps = a.grasps;
    if (a.slip_measured_W) r.slip_measured_m = {a.slip_measured_W->x(), a.slip_measured_W->y()};
    if (slip_true_) r.slip_true_m = {slip_true_->x(), slip_true_->y()};
    const int pocket = scene::PocketOfPart(scene_, r.part);
    PocketScore score;
    if (pocket >= 0) {
      score = ScoreInPocket(scene_.parts[r.part], world_.TruePartPose(r.part),
                            scene_.box.pockets[pocket], world_.TruePocketPose(pocket),
                            world_.options().margin_m);
    }
    r.position_error_m = score.position_error_m;
    r.angle_error_rad = score.angle_error_rad;
    r.fully_inside = score.fully_inside;
    r.cause = ClassifyAttempt(r.match_correct, task::ToString(a.status), score);
    r.note = std::string(task::ToString(a.status)) + (a.stage.empty() ? "" : " at " + a.stage) +
             (a.message.empty() ? "" : ": " + a.message);
    r.sim_s = a.t_end_s - a.t_start_s;
    r.wall_s = wall_of_attempt ? wall_of_attempt() : 0.0;
    const Eigen::Vector3d p_end = world_.TruePartPose(r.part).translation();
    KITTWIN_LOG(kDebug, "truth: " << r.part_name << " at " << p_end.transpose()
                                  << " at the end of its attempt");
    if (p_end.z() > 0.1) {  // off the table and the box: on the hand?
      std::string touching;
      for (int l = 0; l < world_.num_links(); ++l)
        if (world_.LinkTouches(l, r.part, 0.002)) touching += " " + world_.link_name(l);
      KITTWIN_LOG(kDebug, "truth: " << r.part_name << " hangs on" << touching << ", penetration "
                                    << world_.MaxPenetration(r.part) * 1000 << " mm");
    }
    for (int part : placed_)  // who knocked whom out (-vv)
      if (!InPocket(part)) {
        KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " is out of its pocket after "
                                      << "the attempt of " << r.part_name);
      }
    if (r.success()) placed_.push_back(r.part);
    sink_.Record(r);
    slip_true_.reset();
  }
  bool InPocket(int part) const {
    const int pocket = scene::PocketOfPart(scene_, part);
    return pocket >= 0 &&
           ScoreInPocket(scene_.parts[part], world_.TruePartPose(part), scene_.box.pockets[pocket],
                         world_.TruePocketPose(pocket), world_.options().margin_m)
               .fully_inside;
  }
  // The parts that their attempts placed and that are no longer fully inside their pockets now.
  std::vector<std::string> Disturbed() const {
    std::vector<std::string> out;
    for (int part : placed_)
      if (!InPocket(part)) out.push_back(scene_.parts[part].name);
    return out;
  }
  void SavePlacedBox(render::Renderer& renderer) {
    if (picture_dir_.empty() || !box_frame_) return;
    // The box as the overview camera would see it with the arm out of the way: the arm ends the
    // task above the box, at or around the overview camera's pose.
    std::vector<render::PosedMesh> meshes;
    for (const auto& b : world_.VisualBodies())
      if (!b.robot) meshes.push_back({b.mesh, b.X_WM, b.rgb});
    const render::RenderedView v = renderer.Render(meshes, box_frame_->X_WC, box_frame_->frame.K);
    cv::Mat rgb(v.K.height, v.K.width, CV_8UC3, const_cast<uint8_t*>(v.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    Save(bgr, "placed_box.png");
  }

 private:
  int PartOf(const task::AttemptReport& a) const {
    int best = -1;
    double best_d = 0.05;
    for (size_t i = 0; i < start_.size(); ++i) {
      const double d = (start_[i].translation().head<2>() - a.object_centroid_W).norm();
      if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
    return best;
  }
  int HoleOf(const task::AttemptReport& a) const {
    if (a.hole < 0) return -1;
    int best = -1;
    double best_d = 0.05;
    for (size_t k = 0; k < scene_.box.pockets.size(); ++k) {
      const double d =
          (world_.TruePocketPose(static_cast<int>(k)).translation().head<2>() - a.hole_centroid_W)
              .norm();
      if (d < best_d) best_d = d, best = scene_.box.pockets[k].part;
    }
    return best;
  }
  void Save(const cv::Mat& bgr, const std::string& name) {
    const fs::path rel = picture_dir_ / name;
    EnsureDirectory((run_dir_ / rel).parent_path());
    if (cv::imwrite((run_dir_ / rel).string(), bgr)) pictures.push_back(rel.string());
  }
  void DrawOverviews() {
    if (picture_dir_.empty() || !parts_frame_ || !box_frame_) return;
    const auto objects =
        pipeline_.Detect(*parts_frame_, vision::ViewKind::kObjects).Of(vision::ViewKind::kObjects);
    const auto holes = pipeline_.Detect(*box_frame_, vision::ViewKind::kHoles, nullptr, 1000)
                           .Of(vision::ViewKind::kHoles);
    const auto m = pipeline_.Match(objects, holes, pipeline_.params().match_mode);
    Save(vision::DrawMatches(ColourBgr(parts_frame_->frame), objects, ColourBgr(box_frame_->frame),
                             holes, m, false),
         "overviews_matches.png");
  }

  const scene::Scene& scene_;
  physics::World& world_;
  std::optional<Pose> X_TP_grasp_;  // the part in the tool frame at the final grasp
  std::vector<int> placed_;         // parts whose attempt succeeded, in attempt order
  AttemptSink& sink_;
  const vision::Pipeline& pipeline_;
  fs::path run_dir_, picture_dir_;
  bool every_;
  std::vector<Pose> start_;
  Eigen::Vector2d prev_ = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> slip_true_;
  std::optional<PosedFrame> parts_frame_, box_frame_;
  int frame_count_ = 0;
};

// A view of the whole cell from the front right, above the table, looking at the areas.
// An OpenCV camera frame at `eye` looking at `target`, the world's z up in the image.
Pose LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d r = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d d = f.cross(r);
  Pose X = Pose::Identity();
  X.linear().col(0) = r;
  X.linear().col(1) = d;
  X.linear().col(2) = f;
  X.translation() = eye;
  return X;
}

Pose OutsideView(const scene::Scene& s) {
  const Eigen::Vector2d c2 = 0.5 * (s.parts_area.center() + s.box_area.center());
  const Eigen::Vector3d target(c2.x(), c2.y(), s.table_top_z());
  return LookAt(target + Eigen::Vector3d(1.3, -1.1, 1.0), target);
}

// The hand view: from the side and a little above, 0.5 m from the fingertips' area.
Pose HandView(const Pose& X_WT) {
  const Eigen::Vector3d target = X_WT.translation() - Eigen::Vector3d(0, 0, 0.09);
  return LookAt(target + Eigen::Vector3d(0.36, -0.36, 0.12), target);
}

}  // namespace

struct SimIterationRunner::Impl {
  scene::Scene scene;
  SimRunnerOptions options;
  robot::RobotModel arm, gripper;
  physics::WorldOptions world_options;
  std::shared_ptr<render::Renderer> renderer;
};

SimIterationRunner::SimIterationRunner(const scene::Scene& scene, const SimRunnerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->scene = scene;
  impl_->options = options;
  impl_->arm = robot::LoadUrdf(scene.arm_urdf);
  impl_->gripper = robot::LoadUrdf(scene.gripper_urdf);
  impl_->world_options = physics::WorldOptions::FromParams(scene.physics);
  // Check every stage's parameters once, before the first iteration.
  task::StrategyParams::FromParamSet(options.strategy, scene.strategy);
  task::VisionPerception check_vision(scene.vision);
  const task::CellDescription cell = CellFromScene(scene);
  task::PlanningMotion check_motion(cell);
}

SimIterationRunner::~SimIterationRunner() = default;

IterationOutcome SimIterationRunner::Run(int iteration, const fs::path& run_dir,
                                         const fs::path& picture_dir, AttemptSink& sink) {
  const auto t_start = Clock::now();
  const scene::Scene& scene = impl_->scene;
  const Rng it = Rng::ForIteration(impl_->options.seed, static_cast<uint64_t>(iteration));
  Rng layout_rng = it.Derive("layout");
  const scene::Layout layout = scene::SampleLayout(scene, layout_rng);
  sim::SimCell cell(scene, layout, impl_->arm, impl_->gripper, impl_->world_options);
  if (!impl_->renderer) impl_->renderer = std::make_shared<render::Renderer>();
  sim::SimCamera sim_camera(cell.world(), scene.camera, it.Derive("sensor"), {}, &cell.clock(),
                                impl_->renderer);
  StageTimes times;
  TimedCamera camera(sim_camera, times.render);
  task::VisionPerception vision(scene.vision);
  TimedPerception perception(vision, times.vision);
  const task::CellDescription desc = CellFromScene(scene);
  task::PlanningMotion planning(desc);
  TimedMotion motion(planning, times.planning);
  const task::StrategyParams params =
      task::StrategyParams::FromParamSet(impl_->options.strategy, scene.strategy);
  hw::Arm* arm = &cell.arm();
  if (impl_->options.wrap_arm) arm = impl_->options.wrap_arm(cell.arm());
  task::KittingTask task(desc, params, {arm, &cell.gripper(), &camera, &cell.clock()}, perception,
                         motion);
  // kittwin run: an outside view rendered every 1/fps of simulated time.
  int outside_frames = 0;
  if (impl_->options.outside_fps > 0 && !picture_dir.empty()) {
    const fs::path dir = run_dir / picture_dir / "outside";
    EnsureDirectory(dir);
    const Pose X_WC = OutsideView(scene);
    CameraIntrinsics K;
    K.width = 640;
    K.height = 480;
    K.fx = K.fy = 525;
    K.cx = 319.5;
    K.cy = 239.5;
    auto next = std::make_shared<double>(0.0);
    auto renderer = impl_->renderer;
    physics::World* world = &cell.world();
    const int tool_link = world->FindLink("tool_point");
    const double period = 1.0 / impl_->options.outside_fps;
    cell.clock().AddController([=, &outside_frames](double t) {
      if (t + 1e-9 < *next) return;
      *next += period;
      std::vector<render::PosedMesh> meshes;
      for (const auto& b : world->VisualBodies()) meshes.push_back({b.mesh, b.X_WM, b.rgb});
      // Left: the whole cell; right: the hand, followed (what a person watches a grasp with).
      cv::Mat bgr;
      for (int panel = 0; panel < (tool_link >= 0 ? 2 : 1); ++panel) {
        const Pose X = panel == 0 ? X_WC : HandView(world->LinkPose(tool_link));
        const render::RenderedView v = renderer->Render(meshes, X, K);
        cv::Mat rgb(v.K.height, v.K.width, CV_8UC3, const_cast<uint8_t*>(v.rgb.data()));
        cv::Mat one;
        cv::cvtColor(rgb, one, cv::COLOR_RGB2BGR);
        if (bgr.empty()) {
          bgr = one;
        } else {
          cv::hconcat(bgr, one, bgr);
        }
      }
      char name[32];
      std::snprintf(name, sizeof(name), "%05d.png", outside_frames++);
      cv::imwrite((dir / name).string(), bgr);
    });
  }
  Scorer scorer(scene, cell.world(), sink, vision.pipeline(), run_dir, picture_dir,
                impl_->options.keep_every_picture);
  auto attempt_t0 = Clock::now();
  scorer.wall_of_attempt = [&] {
    const double w = Since(attempt_t0);
    attempt_t0 = Clock::now();
    return w;
  };
  Rng task_rng = it.Derive("task");
  task.Run(task_rng, &scorer);
  try {  // the attempts are scored: a picture that cannot be made does not break the iteration
    scorer.SavePlacedBox(*impl_->renderer);
  } catch (const std::exception& e) {
    KITTWIN_LOG(kWarn, "iteration " << iteration << ": no placed-box picture: " << e.what());
  }
  if (impl_->options.done) impl_->options.done();

  IterationOutcome out;
  out.sim_s = cell.world().time_s();
  const double wall = Since(t_start);
  out.timing_s = {{"render", times.render},
                  {"vision", times.vision},
                  {"planning", times.planning},
                  {"physics", std::max(0.0, wall - times.render - times.vision - times.planning)}};
  out.pictures = scorer.pictures;
  out.disturbed = scorer.Disturbed();
  return out;
}

}  // namespace kittwin::bench
