#include "task/vision_perception.h"

#include <cmath>

#include "common/log.h"

namespace kittwin::task {

Blob BlobFromDetection(const vision::Detection& d, int id) {
  Blob b;
  b.outline_W = vision::PlanarOutline(d);
  b.centroid_W = d.centroid_W.head<2>();
  b.area_m2 = d.area_m2;
  b.top_z_W = d.plane_z_W;
  b.step_m = d.step_m;
  b.id = id;
  return b;
}

VisionPerception::VisionPerception(const ParamSet& vision_section,
                                   std::shared_ptr<vision::FrameDump> dump)
    : pipeline_(vision::VisionParams::FromParamSet(vision_section), std::move(dump)) {}

VisionPerception::VisionPerception(vision::VisionParams params,
                                   std::shared_ptr<vision::FrameDump> dump)
    : pipeline_(std::move(params), std::move(dump)) {}

std::vector<Blob> VisionPerception::Detect(const PosedFrame& frame, vision::ViewKind view) {
  const vision::DetectionResult r = pipeline_.Detect(frame, view);
  last_ = r.Of(view);
  std::vector<Blob> blobs;
  for (const vision::Detection& d : last_) {
    vision::Detection copy = d;
    const int id = static_cast<int>(by_id_.size());
    copy.id = id;
    by_id_.push_back(copy);
    blobs.push_back(BlobFromDetection(copy, id));
  }
  return blobs;
}

std::vector<Blob> VisionPerception::Objects(const PosedFrame& frame) {
  return Detect(frame, vision::ViewKind::kObjects);
}

std::vector<Blob> VisionPerception::Holes(const PosedFrame& frame) {
  return Detect(frame, vision::ViewKind::kHoles);
}

std::vector<int> VisionPerception::Match(const std::vector<Blob>& objects,
                                         const std::vector<Blob>& holes, bool global) {
  std::vector<vision::Detection> o, h;
  for (const Blob& b : objects) o.push_back(by_id_.at(b.id));
  for (const Blob& b : holes) h.push_back(by_id_.at(b.id));
  const vision::MatchResult r =
      pipeline_.Match(o, h, global ? vision::MatchMode::kGlobal : vision::MatchMode::kPaper);
  std::vector<int> out(objects.size(), -1);
  for (const vision::Match& m : r.matches) {
    int oi = -1, hi = -1;
    for (size_t i = 0; i < objects.size(); ++i) {
      if (objects[i].id == m.object) oi = static_cast<int>(i);
    }
    for (size_t i = 0; i < holes.size(); ++i) {
      if (holes[i].id == m.hole) hi = static_cast<int>(i);
    }
    if (oi >= 0 && hi >= 0) out[oi] = hi;
  }
  return out;
}

std::optional<double> VisionPerception::PrincipalAngle(const Blob& blob) {
  const vision::Axis axis = pipeline_.PrincipalAxis(by_id_.at(blob.id));
  if (!axis.has_axis) return std::nullopt;
  return axis.angle_rad;
}

double VisionPerception::HoleRotation(const Blob& object, const Blob& hole, bool robust) {
  const vision::IcpResult r =
      pipeline_.HoleRotation(by_id_.at(object.id), by_id_.at(hole.id),
                             robust ? vision::IcpMode::kRobust : vision::IcpMode::kPaper);
  KITTWIN_LOG(
      kDebug,
      "ICP " << vision::ToString(robust ? vision::IcpMode::kRobust : vision::IcpMode::kPaper)
             << ": " << r.angle_rad * 180 / M_PI << " deg, rms " << r.rms_m * 1000 << " mm, spread "
             << r.spread_m * 1000 << " mm" << (r.symmetric ? ", symmetric" : "")
             << (r.inner_points > 0 ? ", with the holes' outlines" : ""));
  return r.symmetric ? 0.0 : r.angle_rad;
}

}  // namespace kittwin::task
