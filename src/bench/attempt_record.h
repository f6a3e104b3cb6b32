// One benchmark record per part attempt and per iteration, and their JSON form (one object per
// line of DIR/attempts.jsonl). Lengths in metres, angles in radians, times in seconds. wall_s and
// the wall-clock breakdown are for timing.json only: nothing in summary.json is computed from them.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace kittwin::bench {

/// Why an attempt failed, in the order the scorer checks them (the first that applies wins).
/// kNone = success. kBroken = the iteration threw before or during this attempt.
enum class FailureCause {
  kNone,
  kBroken,
  kPlanner,
  kMismatch,
  kGraspLost,
  kAngle,
  kPosition,
  kOther
};
const char* ToString(FailureCause cause);
/// Parses the names ToString gives; std::nullopt for anything else.
std::optional<FailureCause> ParseFailureCause(const std::string& name);
/// Every cause except kNone, in a fixed order (used for tables, so they do not depend on data).
const std::vector<FailureCause>& AllFailureCauses();

struct AttemptRecord {
  int iteration = 0;
  int order = 0;  // 0-based position in the iteration's (random) part order
  int part = 0;   // index of the part in the scene
  std::string part_name;
  int hole = -1;  // the pocket the task chose (index of the part it belongs to), -1 none
  bool match_correct = false;
  std::string planner = "not_run";  // planner outcome of the attempt: "solved" or the first failure
  int replans = 0;  // extra planner calls the strategy made (improved: trajectory checks)
  int grasps = 0;   // grasps made (paper: 2)
  std::vector<double> slip_measured_m;  // centroid shift the task measured, world x,y (empty: none)
  std::vector<double> slip_true_m;      // true shift of the part between the grasps, world x,y
  double position_error_m = -1;  // distance of the part's centroid from the pocket's, -1 unknown
  double angle_error_rad = 0;    // yaw in the pocket frame up to the outline's symmetry, |.| <= pi/n
  bool fully_inside = false;     // every footprint corner inside the pocket and the part seated
  FailureCause cause = FailureCause::kOther;
  std::string note;   // free text: the task's status or the error of a broken iteration
  double sim_s = 0;   // simulated time of the attempt
  // The physics watch over every step of the attempt (bench/scoring.h's PhysicsFaultOf): the
  // fastest point of any part, the deepest contact of any part, and whether either broke a
  // physical bound. A fault does not change `cause` (what the truth shows at the end); it says
  // that the simulation behind it is not to be trusted. Older logs without the keys: no fault.
  double peak_part_speed_m_s = 0;
  double peak_penetration_m = 0;
  bool physics_fault = false;
  std::string physics_fault_note;  // which part broke which bound, when and how; "" when none
  double wall_s = 0;  // wall-clock time of the attempt (timing only)

  bool success() const { return cause == FailureCause::kNone; }
};

struct IterationRecord {
  int iteration = 0;
  bool broken = false;
  std::string error;
  int attempts = 0;
  double sim_s = 0;
  double wall_s = 0;
  std::map<std::string, double> timing_s;  // wall-clock by stage: physics, render, vision, planning
  std::vector<std::string> pictures;       // PNG paths relative to the run directory
  // Parts whose attempt placed them but that are no longer fully inside their pocket at the end
  // of the iteration (a later attempt knocked them out): the kit is not complete. Names, in the
  // order of their attempts. Older logs without the key read as none.
  std::vector<std::string> disturbed;
};

nlohmann::json ToJson(const AttemptRecord& a);
nlohmann::json ToJson(const IterationRecord& r);
/// Throw InputError naming `where` when a field is missing or has the wrong type.
AttemptRecord AttemptFromJson(const nlohmann::json& j, const std::string& where);
IterationRecord IterationFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace kittwin::bench
