#include "bench/real_runner.h"

#include <cctype>
#include <cmath>
#include <istream>
#include <ostream>

#include "bench/cell_from_scene.h"
#include "common/rng.h"
#include "geometry/polygon_ops.h"
#include "task/planning_motion.h"
#include "task/vision_perception.h"

namespace kittwin::bench {

const char* ToString(OperatorVerdict v) {
  switch (v) {
    case OperatorVerdict::kInPocket: return "in its pocket";
    case OperatorVerdict::kCornerOut: return "a corner out";
    case OperatorVerdict::kTurned: return "turned";
    case OperatorVerdict::kDropped: return "dropped";
    case OperatorVerdict::kWrongHole: return "wrong hole";
  }
  return "?";
}

FailureCause CauseOf(OperatorVerdict v) {
  switch (v) {
    case OperatorVerdict::kInPocket: return FailureCause::kNone;
    case OperatorVerdict::kCornerOut: return FailureCause::kPosition;
    case OperatorVerdict::kTurned: return FailureCause::kAngle;
    case OperatorVerdict::kDropped: return FailureCause::kGraspLost;
    case OperatorVerdict::kWrongHole: return FailureCause::kMismatch;
  }
  return FailureCause::kOther;
}

std::optional<OperatorVerdict> ParseVerdict(const std::string& answer_in) {
  std::string a;
  for (char c : answer_in)
    if (!std::isspace(static_cast<unsigned char>(c)) || (!a.empty() && a.back() != ' ')) {
      a += std::isspace(static_cast<unsigned char>(c)) ? ' ' : static_cast<char>(std::tolower(c));
    }
  while (!a.empty() && a.back() == ' ') a.pop_back();
  const std::vector<std::pair<std::vector<std::string>, OperatorVerdict>> words = {
      {{"1", "in its pocket", "pocket", "in"}, OperatorVerdict::kInPocket},
      {{"2", "a corner out", "corner out", "corner", "position"}, OperatorVerdict::kCornerOut},
      {{"3", "turned", "angle"}, OperatorVerdict::kTurned},
      {{"4", "dropped"}, OperatorVerdict::kDropped},
      {{"5", "wrong hole", "wrong"}, OperatorVerdict::kWrongHole}};
  for (const auto& [names, v] : words)
    for (const auto& n : names)
      if (a == n) return v;
  return std::nullopt;
}

std::optional<OperatorVerdict> AskOperator(std::istream& in, std::ostream& out,
                                           const AttemptRecord& r) {
  while (true) {
    out << "attempt " << r.order + 1 << " (" << r.part_name << "?; the task: " << r.note
        << ")\n  where is the part? 1 in its pocket, 2 a corner out, 3 turned, 4 dropped, "
           "5 wrong hole: "
        << std::flush;
    std::string line;
    if (!std::getline(in, line)) {
      out << "\n(no answer: the attempt stays unscored)\n";
      return std::nullopt;
    }
    if (auto v = ParseVerdict(line)) return v;
    out << "  '" << line << "' is none of 1-5\n";
  }
}

namespace {

// The scene part whose footprint area is nearest the blob's (0 when there is no blob).
int PartByArea(const scene::Scene& scene, const task::Blob* blob) {
  int best = 0;
  double best_d = INFINITY;
  for (size_t i = 0; blob && i < scene.parts.size(); ++i) {
    const double d = std::abs(geometry::Area(scene.parts[i].footprint) - blob->area_m2);
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

// Records each attempt as it ends, with the operator's verdict when one is asked for.
class Recorder : public task::TaskObserver {
 public:
  Recorder(const scene::Scene& scene, const RealRunnerOptions& o, AttemptSink& sink, int iteration)
      : scene_(scene), options_(o), sink_(sink), iteration_(iteration) {}
  std::vector<task::Blob> objects;
  void OnEvent(task::TaskEvent, const task::AttemptReport&) override {}
  void OnAttempt(const task::AttemptReport& a) override {
    AttemptRecord r = RecordWithoutTruth(scene_, a, objects);
    r.iteration = iteration_;
    if (options_.ask) {
      if (const auto v = options_.ask(r)) {
        r.cause = CauseOf(*v);
        r.fully_inside = *v == OperatorVerdict::kInPocket;
        r.match_correct = *v != OperatorVerdict::kWrongHole && a.hole >= 0;
        r.note += std::string("; operator: ") + ToString(*v);
      }
    }
    sink_.Record(r);
  }

 private:
  const scene::Scene& scene_;
  const RealRunnerOptions& options_;
  AttemptSink& sink_;
  int iteration_;
};

// Keeps the overview's objects for the part labels (TaskReport comes only at the end).
class OverviewKeeper : public task::Perception {
 public:
  OverviewKeeper(task::Perception& inner, std::vector<task::Blob>& objects)
      : inner_(inner), objects_(objects) {}
  std::vector<task::Blob> Objects(const PosedFrame& f) override {
    auto o = inner_.Objects(f);
    if (objects_.empty()) objects_ = o;
    return o;
  }
  std::vector<task::Blob> Holes(const PosedFrame& f) override { return inner_.Holes(f); }
  std::vector<int> Match(const std::vector<task::Blob>& o, const std::vector<task::Blob>& h,
                         bool global) override {
    return inner_.Match(o, h, global);
  }
  std::optional<double> PrincipalAngle(const task::Blob& b) override {
    return inner_.PrincipalAngle(b);
  }
  double HoleRotation(const task::Blob& o, const task::Blob& h, bool robust) override {
    return inner_.HoleRotation(o, h, robust);
  }

 private:
  task::Perception& inner_;
  std::vector<task::Blob>& objects_;
};

}  // namespace

AttemptRecord RecordWithoutTruth(const scene::Scene& scene, const task::AttemptReport& a,
                                 const std::vector<task::Blob>& objects) {
  AttemptRecord r;
  r.order = a.order;
  const bool known = a.object >= 0 && a.object < static_cast<int>(objects.size());
  r.part = PartByArea(scene, known ? &objects[a.object] : nullptr);
  r.part_name = scene.parts.empty() ? "" : scene.parts[r.part].name;
  r.hole = -1;  // which pocket the hole is needs the box's truth or the operator
  r.match_correct = false;
  r.planner = a.status == task::AttemptStatus::kPlanner ? task::ToString(a.planner) : "solved";
  r.replans = a.replans;
  r.grasps = a.grasps;
  if (a.slip_measured_W) r.slip_measured_m = {a.slip_measured_W->x(), a.slip_measured_W->y()};
  r.position_error_m = -1;
  switch (a.status) {
    case task::AttemptStatus::kPlanner: r.cause = FailureCause::kPlanner; break;
    case task::AttemptStatus::kGraspLost: r.cause = FailureCause::kGraspLost; break;
    default: r.cause = FailureCause::kOther;
  }
  r.note = std::string(task::ToString(a.status)) + (a.stage.empty() ? "" : " at " + a.stage) +
           (a.message.empty() ? "" : ": " + a.message) +
           (a.status == task::AttemptStatus::kPlaced ? " (not scored: no truth)" : "");
  r.sim_s = a.t_end_s - a.t_start_s;
  return r;
}

RealIterationRunner::RealIterationRunner(const scene::Scene& scene, RealRunnerOptions options)
    : scene_(scene), options_(std::move(options)) {
  task::StrategyParams::FromParamSet(options_.strategy, scene_.strategy);
  task::VisionPerception check_vision(scene_.vision);
  task::PlanningMotion check_motion(CellFromScene(scene_));
}

IterationOutcome RealIterationRunner::Run(int iteration, const std::filesystem::path&,
                                          const std::filesystem::path&, AttemptSink& sink) {
  const Rng it = Rng::ForIteration(options_.seed, static_cast<uint64_t>(iteration));
  task::VisionPerception vision(scene_.vision, options_.frame_dump);
  Recorder recorder(scene_, options_, sink, iteration);
  OverviewKeeper perception(vision, recorder.objects);
  task::CellDescription desc = CellFromScene(scene_);
  // A calibration file (camera.calibration_file) outranks hardware.hand_eye.
  if (options_.X_FC && scene_.camera.calibration_file.empty()) desc.X_FC = *options_.X_FC;
  task::PlanningMotion motion(desc);
  const task::StrategyParams params =
      task::StrategyParams::FromParamSet(options_.strategy, scene_.strategy);
  const double t0 = options_.hw.clock->Now();
  task::KittingTask task(desc, params, options_.hw, perception, motion);
  Rng task_rng = it.Derive("task");
  task.Run(task_rng, &recorder);
  IterationOutcome out;
  out.sim_s = options_.hw.clock->Now() - t0;
  return out;
}

}  // namespace kittwin::bench
