#include "bench/attempt_record.h"

#include "common/error.h"

namespace kittwin::bench {

const char* ToString(FailureCause cause) {
  switch (cause) {
    case FailureCause::kNone:
      return "none";
    case FailureCause::kBroken:
      return "broken";
    case FailureCause::kPlanner:
      return "planner";
    case FailureCause::kMismatch:
      return "mismatch";
    case FailureCause::kGraspLost:
      return "grasp_lost";
    case FailureCause::kAngle:
      return "angle";
    case FailureCause::kPosition:
      return "position";
    case FailureCause::kOther:
      return "other";
  }
  return "other";
}

std::optional<FailureCause> ParseFailureCause(const std::string& name) {
  for (FailureCause c : {FailureCause::kNone, FailureCause::kBroken, FailureCause::kPlanner,
                         FailureCause::kMismatch, FailureCause::kGraspLost, FailureCause::kAngle,
                         FailureCause::kPosition, FailureCause::kOther}) {
    if (name == ToString(c)) return c;
  }
  return std::nullopt;
}

const std::vector<FailureCause>& AllFailureCauses() {
  static const std::vector<FailureCause> all = {FailureCause::kMismatch,  FailureCause::kPlanner,
                                                FailureCause::kGraspLost, FailureCause::kAngle,
                                                FailureCause::kPosition,  FailureCause::kOther,
                                                FailureCause::kBroken};
  return all;
}

nlohmann::json ToJson(const AttemptRecord& a) {
  nlohmann::json j;
  j["type"] = "attempt";
  j["iteration"] = a.iteration;
  j["order"] = a.order;
  j["part"] = a.part;
  j["part_name"] = a.part_name;
  j["hole"] = a.hole;
  j["match_correct"] = a.match_correct;
  j["planner"] = a.planner;
  j["replans"] = a.replans;
  j["grasps"] = a.grasps;
  j["slip_measured_m"] = a.slip_measured_m;
  j["slip_true_m"] = a.slip_true_m;
  j["position_error_m"] = a.position_error_m;
  j["angle_error_rad"] = a.angle_error_rad;
  j["fully_inside"] = a.fully_inside;
  j["success"] = a.success();
  j["cause"] = ToString(a.cause);
  j["note"] = a.note;
  j["sim_s"] = a.sim_s;
  j["wall_s"] = a.wall_s;
  return j;
}

nlohmann::json ToJson(const IterationRecord& r) {
  nlohmann::json j;
  j["type"] = "iteration";
  j["iteration"] = r.iteration;
  j["broken"] = r.broken;
  j["error"] = r.error;
  j["attempts"] = r.attempts;
  j["sim_s"] = r.sim_s;
  j["wall_s"] = r.wall_s;
  j["timing_s"] = r.timing_s;
  j["pictures"] = r.pictures;
  j["disturbed"] = r.disturbed;
  return j;
}

namespace {
template <typename T>
T Get(const nlohmann::json& j, const char* key, const std::string& where) {
  auto it = j.find(key);
  if (it == j.end()) throw InputError(where + ": missing key '" + key + "'");
  try {
    return it->template get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(where + ": key '" + key + "' has the wrong type: " + it->dump());
  }
}
}  // namespace

AttemptRecord AttemptFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": not a JSON object");
  AttemptRecord a;
  a.iteration = Get<int>(j, "iteration", where);
  a.order = Get<int>(j, "order", where);
  a.part = Get<int>(j, "part", where);
  a.part_name = Get<std::string>(j, "part_name", where);
  a.hole = Get<int>(j, "hole", where);
  a.match_correct = Get<bool>(j, "match_correct", where);
  a.planner = Get<std::string>(j, "planner", where);
  a.replans = Get<int>(j, "replans", where);
  a.grasps = Get<int>(j, "grasps", where);
  a.slip_measured_m = Get<std::vector<double>>(j, "slip_measured_m", where);
  a.slip_true_m = Get<std::vector<double>>(j, "slip_true_m", where);
  a.position_error_m = Get<double>(j, "position_error_m", where);
  a.angle_error_rad = Get<double>(j, "angle_error_rad", where);
  a.fully_inside = Get<bool>(j, "fully_inside", where);
  const std::string cause = Get<std::string>(j, "cause", where);
  auto c = ParseFailureCause(cause);
  if (!c) throw InputError(where + ": key 'cause' has unknown value '" + cause + "'");
  a.cause = *c;
  a.note = Get<std::string>(j, "note", where);
  a.sim_s = Get<double>(j, "sim_s", where);
  a.wall_s = Get<double>(j, "wall_s", where);
  return a;
}

IterationRecord IterationFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": not a JSON object");
  IterationRecord r;
  r.iteration = Get<int>(j, "iteration", where);
  r.broken = Get<bool>(j, "broken", where);
  r.error = Get<std::string>(j, "error", where);
  r.attempts = Get<int>(j, "attempts", where);
  r.sim_s = Get<double>(j, "sim_s", where);
  r.wall_s = Get<double>(j, "wall_s", where);
  r.timing_s = Get<std::map<std::string, double>>(j, "timing_s", where);
  r.pictures = Get<std::vector<std::string>>(j, "pictures", where);
  if (j.contains("disturbed")) r.disturbed = Get<std::vector<std::string>>(j, "disturbed", where);
  return r;
}

}  // namespace kittwin::bench
