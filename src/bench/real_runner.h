// One iteration on hardware that has no truth (the real cell, or the twin served over the wire
// and driven as if it were real): the kitting task on the given hw ports with the real vision
// and planner, every attempt recorded with the task's own outcome. Without an operator the part
// is named by the scene part whose footprint area is nearest the overview blob's (a label, not a
// score) and a "placed" counts as cause other ("not scored"); an OperatorScore replaces that.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "bench/runner.h"
#include "scene/scene.h"
#include "task/kitting_task.h"

namespace kittwin::vision {
class FrameDump;
}

namespace kittwin::bench {

/// What an operator saw after an attempt (kittwin run --score ask), as the paper scored.
enum class OperatorVerdict { kInPocket, kCornerOut, kTurned, kDropped, kWrongHole };
const char* ToString(OperatorVerdict v);
/// The record's cause for a verdict: none, position, angle, grasp_lost, mismatch.
FailureCause CauseOf(OperatorVerdict v);
/// "1".."5" or the verdict's words ("in its pocket", "pocket", "corner", "turned", "dropped",
/// "wrong hole", "wrong"); nullopt for anything else.
std::optional<OperatorVerdict> ParseVerdict(const std::string& answer);
/// Asks on `out` what became of the attempt and reads answers from `in` until one parses;
/// nullopt at the end of `in` (the attempt stays unscored).
std::optional<OperatorVerdict> AskOperator(std::istream& in, std::ostream& out,
                                           const AttemptRecord& attempt);

struct RealRunnerOptions {
  std::string strategy = "paper";
  uint64_t seed = 0;  // the task's random order (Rng::ForIteration(seed, i).Derive("task"))
  task::TaskHardware hw;  // every port must outlive the runner
  std::optional<Pose> X_FC;  // the hand-eye of the hardware section (else the scene camera's)
  /// Optional: asked after each attempt (the record as the task reports it); nullopt = no answer.
  std::function<std::optional<OperatorVerdict>(const AttemptRecord&)> ask;
  /// Optional: where the task's vision leaves every frame it sees and every ICP (null: nowhere).
  std::shared_ptr<vision::FrameDump> frame_dump;
};

class RealIterationRunner : public IterationRunner {
 public:
  /// Throws InputError for bad strategy/vision/planning parameters of `scene` (copied).
  RealIterationRunner(const scene::Scene& scene, RealRunnerOptions options);

  IterationOutcome Run(int iteration, const std::filesystem::path& run_dir,
                       const std::filesystem::path& picture_dir, AttemptSink& sink) override;

 private:
  scene::Scene scene_;
  RealRunnerOptions options_;
};

/// The record of one attempt from the task's report alone (no truth): see the file comment.
AttemptRecord RecordWithoutTruth(const scene::Scene& scene, const task::AttemptReport& a,
                                 const std::vector<task::Blob>& objects);

}  // namespace kittwin::bench
