#include "task/hand.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/log.h"
#include "task/hand_fit.h"
#include "task/task_geometry.h"

namespace kittwin::task {

HandParams HandParams::Read(const ParamSet& p, bool improved) {
  HandParams s;
  if (improved) {
    s.box_release_margin = 25;
    s.preshape_fingers = true;
    s.preshape_turn_step_rad = 15 * M_PI / 180;
    s.preshape_max_turn_rad = 30 * M_PI / 180;
    s.pinch_below_width_m = -1;  // from the pads (hand_fit.h)
    s.check_hold = true;
  }
  s.preshape_fingers = p.Bool("preshape_fingers", s.preshape_fingers);
  s.approach_position = p.Int("approach_position", s.approach_position, 0, 254);
  s.preshape_step = p.Int("preshape_step", s.preshape_step, 1, 255);
  s.preshape_turn_step_rad =
      p.Double("preshape_turn_step_rad", s.preshape_turn_step_rad, 0.0, M_PI / 2);
  s.preshape_max_turn_rad =
      p.Double("preshape_max_turn_rad", s.preshape_max_turn_rad, 0.0, M_PI / 2);
  s.release_margin = p.Int("release_margin", s.release_margin, 0, 255);
  s.box_release_margin = p.Int("box_release_margin", s.box_release_margin, 0, 255);
  s.check_hold = p.Bool("check_hold", s.check_hold);
  s.approach_height_m = p.Double("approach_height_m", s.approach_height_m, 0.005, 0.5);
  s.fingertip_clearance_m = p.Double("fingertip_clearance_m", s.fingertip_clearance_m, 0.0, 0.1);
  s.gripper_mode = p.Choice("gripper_mode", s.gripper_mode, {"basic", "pinch", "wide"});
  s.pinch_below_width_m = p.Double("pinch_below_width_m", s.pinch_below_width_m, -1.0, 0.5);
  s.mode_change_s = p.Double("mode_change_s", s.mode_change_s, 0.0, 10.0);
  s.grip_speed = p.Int("grip_speed", s.grip_speed, 0, 255);
  s.grip_force = p.Int("grip_force", s.grip_force, 0, 255);
  s.open_position = p.Int("open_position", s.open_position, 0, 255);
  s.close_position = p.Int("close_position", s.close_position, 0, 255);
  s.settle_s = p.Double("settle_s", s.settle_s, 0.0, 10.0);
  s.closing_axis = p.Choice("closing_axis", s.closing_axis, {"x", "y"});
  return s;
}

Hand::Hand(const TaskPorts& ports, Obstacles& obstacles, const HandParams& p)
    : ports_(ports), obstacles_(obstacles), p_(p) {}

double Hand::AboveToolZ(double top_z) const { return top_z + reach_open_ + p_.approach_height_m; }

double Hand::GraspToolZ(double support_z) const {
  return support_z + reach_close_ + p_.fingertip_clearance_m;
}

void Hand::Command(int position) {
  ports_.hw.gripper->Command(static_cast<uint8_t>(position), static_cast<uint8_t>(p_.grip_speed),
                             static_cast<uint8_t>(p_.grip_force));
  ports_.hw.gripper->WaitForMotion(3.0);
  if (p_.settle_s > 0) ports_.hw.clock->Sleep(p_.settle_s);
}

bool Hand::Close() {
  Command(p_.close_position);
  const hw::GripperStatus st = ports_.hw.gripper->GetStatus();
  KITTWIN_LOG(kDebug, "closed from " << opening_ << ": gSTA " << int(st.gSTA) << " gDT "
                                     << int(st.gDT[0]) << int(st.gDT[1]) << int(st.gDT[2])
                                     << " gPO " << int(st.gPO[0]) << " " << int(st.gPO[1]) << " "
                                     << int(st.gPO[2]));
  contact_position_ = std::min({st.gPO[0], st.gPO[1], st.gPO[2]});
  last_contact_ = contact_position_;
  return st.FingersInContact() >= 2;
}

void Hand::Open(bool in_box) {
  // Letting go: at least release_margin counts wider than where the fingers stopped on the
  // part, so that lifting does not drag it along; never narrower than the chosen opening.
  // Where the planner's model says the wider fingers would meet a neighbour, open less.
  int open = opening_;
  if (contact_position_ >= 0) {
    const Pose X_WF = ports_.X_WF();
    const bool narrow = in_box && obstacles_.placed_are_obstacles();
    const int just_free = narrow
                              ? BoxReleasePosition()
                              : std::max(p_.open_position, contact_position_ - p_.release_margin);
    const int widest = narrow ? just_free : std::min(open, just_free);
    narrow_release_ = narrow_release_ || narrow;
    open = widest;  // nothing free: the widest, and the next move's start check says why
    bool free = false;
    for (int o = widest; o <= contact_position_ - p_.release_margin / 3; o += 10) {
      ports_.motion.SetFingerPosition(o);
      if (ports_.motion.IsFree(X_WF)) {
        open = o;
        free = true;
        break;
      }
    }
    KITTWIN_LOG(kDebug, "open to " << open << " (contact at " << contact_position_ << ", "
                                   << (free ? "clear" : "nothing clears") << ")");
    contact_position_ = -1;
  }
  ports_.motion.SetFingerPosition(open);
  hand_position_ = open;
  Command(open);
}

void Hand::ReopenAfterNarrowRelease() {
  // (Not where the planner's model says the opening fingers would meet the arm's own forearm.)
  if (!narrow_release_) return;
  narrow_release_ = false;
  ports_.motion.SetFingerPosition(opening_);
  if (ports_.motion.IsFree(ports_.X_WF())) {
    Open();
  } else {
    ports_.motion.SetFingerPosition(hand_position_);
  }
}

int Hand::BoxReleasePosition() const {
  return std::max(p_.open_position, contact_position_ - p_.box_release_margin);
}

void Hand::SetOpening(int position) {
  opening_ = position;
  reach_open_ = ports_.motion.FingerReach(position, position);
  reach_close_ = ports_.motion.FingerReach(position, p_.close_position);
  ports_.motion.SetFingerPosition(position);
}

namespace {
// The grasp's turns off the principal axis to try, in order: 0, then +-step, +-2 steps, ... up
// to max_turn (a grasp a little off the axis is better than none).
std::vector<double> PreshapeTurns(double step, double max_turn) {
  std::vector<double> turns = {0.0};
  if (step > 0) {
    for (double t = step; t <= max_turn + 1e-9; t += step) {
      turns.push_back(t);
      turns.push_back(-t);
    }
  }
  return turns;
}
}  // namespace

bool Hand::ChooseOpening(int obj, const Blob& target, double support_z, const Eigen::Vector2d& xy,
                         double* yaw) {
  if (!p_.preshape_fingers) {
    SetOpening(p_.open_position);
    return true;
  }
  // The target is an obstacle too: an opening whose fingers would touch it is too narrow.
  obstacles_.Set(obj, PerceivedObstacle{"target", target.outline_W, support_z, target.top_z_W});
  // Finger A on either side of the part, across its principal axis; when no opening clears the
  // neighbours that way, turned from it by preshape_turn_step_rad, 2 steps, ... up to
  // preshape_max_turn_rad.
  const std::vector<double> turns =
      PreshapeTurns(p_.preshape_turn_step_rad, p_.preshape_max_turn_rad);
  const double axis_yaw = *yaw;
  const Pose& X_FT = ports_.cell.X_FT;
  int chosen = -1;
  double chosen_turn = 0.0;
  for (double turn : turns) {
    const double yaws[2] = {axis_yaw + turn, axis_yaw + turn + M_PI};
    for (int p = p_.open_position;
         p <= std::max(p_.open_position, p_.approach_position) && chosen < 0;
         p += p_.preshape_step) {
      SetOpening(p);
      for (double y : yaws) {
        if (ports_.motion.IsFree(FlangeForTool({xy.x(), xy.y(), GraspToolZ(support_z)}, y, X_FT)) &&
            ports_.motion.IsFree(
                FlangeForTool({xy.x(), xy.y(), AboveToolZ(target.top_z_W)}, y, X_FT))) {
          chosen = p;
          chosen_turn = turn;
          *yaw = y;
          break;
        }
      }
    }
    if (chosen >= 0) break;
  }
  obstacles_.Set(obj);
  KITTWIN_LOG(kDebug, "preshape for object " << obj << ": " << chosen << ", turned "
                                             << chosen_turn * 180 / M_PI
                                             << " deg off the principal axis");
  // Nothing fits: open wide and let the planner say why.
  SetOpening(chosen >= 0 ? chosen : p_.open_position);
  return chosen >= 0;
}

hw::GripperMode Hand::BaseMode() const {
  return p_.gripper_mode == "pinch"  ? hw::GripperMode::kPinch
         : p_.gripper_mode == "wide" ? hw::GripperMode::kWide
                                     : hw::GripperMode::kBasic;
}

void Hand::UseMode(hw::GripperMode mode) {
  if (mode_ == mode) return;
  const bool first = !mode_.has_value();
  mode_ = mode;
  ports_.hw.gripper->SetMode(mode);
  ports_.motion.SetFingerMode(mode);
  SetOpening(opening_);  // the reaches of the same opening in the new mode
  if (!first && p_.mode_change_s > 0) ports_.hw.clock->Sleep(p_.mode_change_s);
}

void Hand::UseModeFor(int obj, const Blob& b, std::optional<double> axis) {
  if (p_.pinch_below_width_m == 0) return;
  const double width = WidthAcross(b.outline_W, axis.value_or(0.0));
  const double length = WidthAcross(b.outline_W, axis.value_or(0.0) + M_PI / 2);
  bool pinch = false;
  if (b.outline_W.empty()) {
    pinch = false;
  } else if (p_.pinch_below_width_m > 0) {
    pinch = width < p_.pinch_below_width_m;
  } else if (const std::optional<PadLayout> pads = Pads()) {
    pinch = PinchFor(*pads, width, length);
  }
  KITTWIN_LOG(kDebug, "object " << obj << " is " << width * 1e3 << " mm across its axis, "
                                << length * 1e3 << " mm along it: "
                                << (pinch ? "pinch" : p_.gripper_mode) << " mode");
  UseMode(pinch ? hw::GripperMode::kPinch : BaseMode());
}

std::optional<PadLayout> Hand::Pads() {
  if (!pads_) {
    const auto basic = ports_.motion.FingerPads(p_.open_position, hw::GripperMode::kBasic);
    const auto pinch = ports_.motion.FingerPads(p_.open_position, hw::GripperMode::kPinch);
    if (!basic || !pinch) return std::nullopt;
    pads_ = PadLayoutOf(*basic, *pinch);
    KITTWIN_LOG(kDebug, "pads: B and C " << pads_->bc_centre_span_m * 1e3
                                         << " mm apart (basic), pinch opening "
                                         << pads_->pinch_opening_m * 1e3 << " mm");
  }
  return pads_;
}

double Hand::PredictReleaseRaise(const Eigen::Vector2d& xy, double yaw, double z, double max) {
  // Only the placed parts: the descent's other obstacles (the box, the table's parts) are far
  // from a hand over its pocket, and the part it will hold is by design inside its outline.
  ports_.motion.SetObstacles(obstacles_.placed());
  ports_.motion.SetFingerPosition(
      std::max(p_.open_position, last_contact_ - p_.box_release_margin));
  double raise = 0.0;
  for (; raise <= max + 1e-9; raise += 0.002) {
    if (ports_.motion.IsFree(FlangeForTool({xy.x(), xy.y(), z + raise}, yaw, ports_.cell.X_FT)))
      break;
  }
  ports_.motion.SetFingerPosition(hand_position_);  // where the last Open() left the fingers
  obstacles_.Restore();
  return raise;
}

double Hand::RaisedGraspHold() {
  const auto pads = ports_.motion.FingerPads(std::max(0, last_contact_), mode_.value_or(BaseMode()));
  return pads ? task::RaisedGraspHold(*pads) : std::numeric_limits<double>::infinity();
}

bool Hand::StillHolding(AttemptReport& a, const std::string& stage) {
  if (!p_.check_hold) return true;
  const hw::GripperStatus st = ports_.hw.gripper->GetStatus();
  if (st.FingersInContact() >= 2) return true;
  KITTWIN_LOG(kDebug, "after " << stage << ": gDT " << int(st.gDT[0]) << int(st.gDT[1])
                               << int(st.gDT[2]) << " gPO " << int(st.gPO[0]) << " "
                               << int(st.gPO[1]) << " " << int(st.gPO[2])
                               << ": the part is not in the hand");
  a.status = AttemptStatus::kGraspLost;
  a.stage = stage;
  a.message = "the fingers closed past the part: it is not in the hand";
  return false;
}

}  // namespace kittwin::task
