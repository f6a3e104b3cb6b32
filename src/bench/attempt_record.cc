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

namespace {

// The fields of an attempt's JSON object, one list for writing and reading (the object also has
// "type" and the derived "success", and the physics watch's optional fields, PhysicsFields).
// Record is AttemptRecord or const AttemptRecord.
template <typename Record, typename Field>
void AttemptFields(Record& a, Field&& field) {
  field("iteration", a.iteration);
  field("order", a.order);
  field("part", a.part);
  field("part_name", a.part_name);
  field("hole", a.hole);
  field("match_correct", a.match_correct);
  field("planner", a.planner);
  field("replans", a.replans);
  field("grasps", a.grasps);
  field("slip_measured_m", a.slip_measured_m);
  field("slip_true_m", a.slip_true_m);
  field("position_error_m", a.position_error_m);
  field("angle_error_rad", a.angle_error_rad);
  field("fully_inside", a.fully_inside);
  field("cause", a.cause);
  field("note", a.note);
  field("sim_s", a.sim_s);
  field("wall_s", a.wall_s);
}

// The physics watch's fields, written always, read when present (older logs: no fault).
template <typename Record, typename Field>
void PhysicsFields(Record& a, Field&& field) {
  field("peak_part_speed_m_s", a.peak_part_speed_m_s);
  field("peak_penetration_m", a.peak_penetration_m);
  field("physics_fault", a.physics_fault);
  field("physics_fault_note", a.physics_fault_note);
}

// The fields of an iteration's JSON object but "type" and the optional "disturbed".
template <typename Record, typename Field>
void IterationFields(Record& r, Field&& field) {
  field("iteration", r.iteration);
  field("broken", r.broken);
  field("error", r.error);
  field("attempts", r.attempts);
  field("sim_s", r.sim_s);
  field("wall_s", r.wall_s);
  field("timing_s", r.timing_s);
  field("pictures", r.pictures);
}

template <typename T>
void Put(nlohmann::json& j, const char* key, const T& value) {
  j[key] = value;
}
void Put(nlohmann::json& j, const char* key, FailureCause cause) { j[key] = ToString(cause); }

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

template <typename T>
void Take(const nlohmann::json& j, const char* key, const std::string& where, T& value) {
  value = Get<T>(j, key, where);
}
void Take(const nlohmann::json& j, const char* key, const std::string& where, FailureCause& c) {
  const std::string name = Get<std::string>(j, key, where);
  const auto parsed = ParseFailureCause(name);
  if (!parsed) {
    throw InputError(where + ": key '" + key + "' has unknown value '" + name + "'");
  }
  c = *parsed;
}

}  // namespace

nlohmann::json ToJson(const AttemptRecord& a) {
  nlohmann::json j;
  j["type"] = "attempt";
  AttemptFields(a, [&j](const char* key, const auto& value) { Put(j, key, value); });
  j["success"] = a.success();
  PhysicsFields(a, [&j](const char* key, const auto& value) { Put(j, key, value); });
  return j;
}

nlohmann::json ToJson(const IterationRecord& r) {
  nlohmann::json j;
  j["type"] = "iteration";
  IterationFields(r, [&j](const char* key, const auto& value) { Put(j, key, value); });
  j["disturbed"] = r.disturbed;
  return j;
}

AttemptRecord AttemptFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": not a JSON object");
  AttemptRecord a;
  AttemptFields(a, [&](const char* key, auto& value) { Take(j, key, where, value); });
  PhysicsFields(a, [&](const char* key, auto& value) {
    if (j.contains(key)) Take(j, key, where, value);
  });
  return a;
}

IterationRecord IterationFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": not a JSON object");
  IterationRecord r;
  IterationFields(r, [&](const char* key, auto& value) { Take(j, key, where, value); });
  if (j.contains("disturbed")) Take(j, "disturbed", where, r.disturbed);  // older logs: none
  return r;
}

}  // namespace kittwin::bench
