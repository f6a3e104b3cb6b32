// The Perception port on the real vision pipeline (src/vision): detections become Blobs (W xy
// outlines), matching is the pipeline's greedy (paper) or global (Hungarian) mode, the principal
// axis its PCA, the rotation its ICP in paper or robust mode. Reads the scene's vision: section
// (VisionParams::FromParamSet: InputError on a bad or unknown key). A FrameDump handed in keeps
// every frame the pipeline sees and every ICP it draws.
#pragma once

#include <memory>

#include "common/params.h"
#include "task/perception.h"
#include "vision/pipeline.h"

namespace kittwin::task {

class VisionPerception : public Perception {
 public:
  explicit VisionPerception(const ParamSet& vision_section,
                            std::shared_ptr<vision::FrameDump> dump = nullptr);
  explicit VisionPerception(vision::VisionParams params,
                            std::shared_ptr<vision::FrameDump> dump = nullptr);

  std::vector<Blob> Objects(const PosedFrame& frame) override;
  std::vector<Blob> Holes(const PosedFrame& frame) override;
  std::vector<int> Match(const std::vector<Blob>& objects, const std::vector<Blob>& holes,
                         bool global) override;
  std::optional<double> PrincipalAngle(const Blob& blob) override;
  double HoleRotation(const Blob& object, const Blob& hole, bool robust) override;

  const vision::Pipeline& pipeline() const { return pipeline_; }
  /// The detections behind the blobs of the last Objects/Holes call (for pictures).
  const std::vector<vision::Detection>& last_detections() const { return last_; }
  /// The detection behind a blob this perception returned (its id is the blob's), for pictures.
  /// Throws std::out_of_range for a blob it did not make.
  const vision::Detection& DetectionOf(const Blob& blob) const { return by_id_.at(blob.id); }

 private:
  std::vector<Blob> Detect(const PosedFrame& frame, vision::ViewKind view);
  vision::Pipeline pipeline_;
  std::vector<vision::Detection> last_;
  // Detections by blob id, kept so that matching and ICP see the pipeline's own values.
  std::vector<vision::Detection> by_id_;
};

/// A Blob from a detection (outline projected to W xy).
Blob BlobFromDetection(const vision::Detection& d, int id);

}  // namespace kittwin::task
