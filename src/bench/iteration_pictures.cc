#include "bench/iteration_pictures.h"

#include <cstdio>
#include <utility>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/file_io.h"
#include "common/log.h"
#include "vision/debug_draw.h"

namespace kittwin::bench {

namespace fs = std::filesystem;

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

cv::Mat ViewBgr(const render::RenderedView& v) {
  cv::Mat rgb(v.K.height, v.K.width, CV_8UC3, const_cast<uint8_t*>(v.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

IterationPictures::IterationPictures(const task::VisionPerception& vision, fs::path run_dir,
                                     fs::path picture_dir, bool every)
    : vision_(vision),
      run_dir_(std::move(run_dir)),
      picture_dir_(std::move(picture_dir)),
      every_(every) {}

void IterationPictures::OnFrame(const std::string& step, const PosedFrame& f) {
  if (picture_dir_.empty()) return;
  if (step == "parts_overview") parts_frame_ = f;
  if (step == "box_overview") box_frame_ = f;
  if (every_) SaveDetections(step, f);
}

// The detections (green) and rejected candidates with their rule (red) of what the task saw.
void IterationPictures::SaveDetections(const std::string& step, const PosedFrame& f) {
  char name[64];
  std::snprintf(name, sizeof(name), "%03d_%s.png", frame_count_++, step.c_str());
  cv::Mat bgr = ColourBgr(f.frame);
  const vision::ViewKind kind = step.find("hole") != std::string::npos || step == "box_overview"
                                    ? vision::ViewKind::kHoles
                                    : vision::ViewKind::kObjects;
  const vision::DetectionResult r = vision_.pipeline().Detect(f, kind);
  vision::DrawDetections(bgr, r.detections, r.rejected);
  Save(bgr, name);
}

void IterationPictures::OnMatched(const task::TaskReport& overviews) {
  if (picture_dir_.empty() || !parts_frame_ || !box_frame_) return;
  const auto detection_of = [this](const task::Blob& b) -> const vision::Detection& {
    return vision_.DetectionOf(b);
  };
  Save(OverviewsMatchesPicture(ColourBgr(parts_frame_->frame), ColourBgr(box_frame_->frame),
                               overviews, detection_of, verdict),
       "overviews_matches.png");
}

void IterationPictures::SavePlacedBox(render::Renderer& renderer,
                                      const std::vector<render::PosedMesh>& meshes) {
  if (picture_dir_.empty() || !box_frame_) return;
  const render::RenderedView v = renderer.Render(meshes, box_frame_->X_WC, box_frame_->frame.K);
  Save(ViewBgr(v), "placed_box.png");
}

bool SavePng(const fs::path& path, const cv::Mat& bgr) {
  std::vector<uint8_t> png;
  try {
    if (!cv::imencode(".png", bgr, png)) throw RuntimeFailure("cannot encode the picture");
    WriteFileAtomic(path, std::string(png.begin(), png.end()));
  } catch (const std::exception& e) {
    KITTWIN_LOG(kWarn, "picture " << path.string() << " not written: " << e.what());
    return false;
  }
  return true;
}

void IterationPictures::Save(const cv::Mat& bgr, const std::string& name) {
  const fs::path rel = picture_dir_ / name;
  EnsureDirectory((run_dir_ / rel).parent_path());
  if (SavePng(run_dir_ / rel, bgr)) written_.push_back(rel.string());
}

namespace {

// (object index, hole index) of each object the task gave a hole, in object order.
std::vector<std::pair<int, int>> DecidedPairs(const task::TaskReport& overviews) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < overviews.objects.size() && i < overviews.matches.size(); ++i) {
    const int h = overviews.matches[i];
    if (h >= 0 && h < static_cast<int>(overviews.holes.size()))
      out.emplace_back(static_cast<int>(i), h);
  }
  return out;
}

}  // namespace

vision::MatchResult DecidedMatches(const task::TaskReport& overviews) {
  vision::MatchResult out;
  for (const auto& [o, h] : DecidedPairs(overviews))
    out.matches.push_back({overviews.objects[o].id, overviews.holes[h].id, 0.0});
  return out;
}

cv::Mat OverviewsMatchesPicture(
    const cv::Mat& parts_bgr, const cv::Mat& box_bgr, const task::TaskReport& overviews,
    const std::function<const vision::Detection&(const task::Blob&)>& detection_of,
    const BlobVerdict& verdict) {
  std::vector<vision::Detection> objects, holes;
  for (const task::Blob& b : overviews.objects) objects.push_back(detection_of(b));
  for (const task::Blob& b : overviews.holes) holes.push_back(detection_of(b));
  std::vector<vision::MatchVerdict> verdicts;
  for (const auto& [o, h] : DecidedPairs(overviews))
    verdicts.push_back(verdict ? verdict(overviews.objects[o], overviews.holes[h])
                               : vision::MatchVerdict::kUnknown);
  return vision::DrawMatches(parts_bgr, objects, box_bgr, holes, DecidedMatches(overviews), false,
                             verdicts);
}

}  // namespace kittwin::bench
