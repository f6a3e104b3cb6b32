#include "task/look.h"

#include <cmath>

#include "common/log.h"
#include "task/task_geometry.h"

namespace kittwin::task {

namespace {
// A free-text value (ParamSet has typed reads only: the value itself is the one allowed choice).
std::string Text(const ParamSet& p, const std::string& key, const std::string& fallback) {
  if (!p.Has(key)) return p.Choice(key, fallback, {fallback});
  return p.Choice(key, fallback, {p.values().at(key)});
}
}  // namespace

LookParams LookParams::Read(const ParamSet& p, bool improved) {
  LookParams s;
  if (improved) {
    s.robust_icp = true;
    s.max_relooks = 2;
  }
  s.robust_icp = p.Bool("robust_icp", s.robust_icp);
  s.max_relooks = p.Int("max_relooks", s.max_relooks, 0, 2);
  s.close_look_height_m = p.Double("close_look_height_m", s.close_look_height_m, 0.2, 2.0);
  s.overview_height_m = p.Double("overview_height_m", s.overview_height_m, 0.2, 3.0);
  s.search_radius_m = p.Double("search_radius_m", s.search_radius_m, 0.001, 0.5);
  s.parts_view = Text(p, "parts_view", s.parts_view);
  s.box_view = Text(p, "box_view", s.box_view);
  return s;
}

Looks::Looks(const TaskPorts& ports, Moves& moves, const LookParams& p)
    : ports_(ports), moves_(moves), p_(p) {}

PosedFrame Looks::Capture(const std::string& step) {
  PosedFrame pf;
  pf.frame = ports_.hw.camera->Capture();
  // The intrinsics the cell description gives (nominal or calibrated), not the device's own.
  const CameraIntrinsics& K = ports_.cell.K;
  if (K.fx > 0 && K.width == pf.frame.K.width && K.height == pf.frame.K.height) pf.frame.K = K;
  pf.X_WC = ports_.X_WF() * ports_.cell.X_FC;
  if (ports_.observer) ports_.observer->OnFrame(step, pf);
  return pf;
}

std::optional<Blob> Looks::Nearest(const std::vector<Blob>& blobs, const Eigen::Vector2d& p) const {
  std::optional<Blob> best;
  double best_d = p_.search_radius_m;
  for (const Blob& b : blobs) {
    const double d = (b.centroid_W - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = b;
    }
  }
  return best;
}

Pose Looks::Above(const Eigen::Vector2d& xy, double yaw) const {
  return FlangeForCamera({xy.x(), xy.y(), ports_.cell.table_top_z() + p_.close_look_height_m}, yaw,
                         ports_.cell.X_FC);
}

double Looks::PixelFootprint(double z_W) const {
  const double range = ports_.cell.table_top_z() + p_.close_look_height_m - z_W;
  return ports_.cell.K.fx > 0 ? range / ports_.cell.K.fx : 0.0;
}

double Looks::Rotation(const Blob& object, const Blob& hole) const {
  return ports_.perception.HoleRotation(object, hole, p_.robust_icp);
}

std::optional<PosedFrame> Looks::Overview(const std::string& view, const AreaXY& area,
                                          const std::string& step, AttemptReport* a) {
  const CellDescription& cell = ports_.cell;
  Pose X_WF;
  if (auto it = cell.views.find(view); it != cell.views.end()) {
    X_WF = it->second * cell.X_FC.inverse();
  } else {
    X_WF = FlangeForCamera(
        {area.center().x(), area.center().y(), cell.table_top_z() + p_.overview_height_m},
        moves_.CurrentYaw(), cell.X_FC);
  }
  if (moves_.Free(X_WF, a, step) != Move::kOk) return std::nullopt;
  return Capture(step);
}

void Looks::Overviews(TaskReport& report, AttemptReport& setup) {
  std::optional<PosedFrame> parts =
      Overview(p_.parts_view, ports_.cell.parts_area, "parts_overview", &setup);
  if (parts) report.objects = ports_.perception.Objects(*parts);
  std::optional<PosedFrame> box =
      Overview(p_.box_view, ports_.cell.box_area, "box_overview", &setup);
  if (box) report.holes = ports_.perception.Holes(*box);
  if (!parts || !box) {
    KITTWIN_LOG(kWarn, "overview failed: " << setup.stage << ": " << setup.message);
  }
}

std::optional<Blob> Looks::AtObject(int obj, AttemptReport& a, double look_yaw, Pose* X_look) {
  // The camera straight above the object's centroid. Where the arm's own links hide it from the
  // wrist camera, look again with the hand turned a quarter turn either way (max_relooks), which
  // moves the forearm out of the view.
  std::optional<Blob> b;
  for (int k = 0; k <= p_.max_relooks && !b; ++k) {
    const double yaw = look_yaw + (k == 0 ? 0.0 : (k % 2 == 1 ? 1 : -1) * M_PI / 2);
    *X_look = Above(a.object_centroid_W, yaw);
    if (moves_.Free(*X_look, &a, "look_object") != Move::kOk) return std::nullopt;
    const std::vector<Blob> close = ports_.perception.Objects(Capture("close_object"));
    b = Nearest(close, a.object_centroid_W);
    for (const Blob& c : close) {
      KITTWIN_LOG(kDebug, "close look at object " << obj << " (" << a.object_centroid_W.transpose()
                                                  << "): blob at " << c.centroid_W.transpose()
                                                  << " top " << c.top_z_W);
    }
    if (!b && k < p_.max_relooks) {
      KITTWIN_LOG(kDebug, "object " << obj << " not seen; looking again turned");
    }
  }
  if (!b) {
    a.status = AttemptStatus::kNotSeen;
    a.stage = "look_object";
  }
  return b;
}

bool Looks::From(const Pose& X_WF, const std::string& stage, const std::string& step,
                 Feature feature, const Eigen::Vector2d& near, AttemptReport& a,
                 std::optional<Blob>* seen) {
  if (moves_.Free(X_WF, &a, stage) != Move::kOk) return false;
  const PosedFrame frame = Capture(step);
  *seen = Nearest(feature == Feature::kObject ? ports_.perception.Objects(frame)
                                              : ports_.perception.Holes(frame),
                  near);
  return true;
}

}  // namespace kittwin::task
