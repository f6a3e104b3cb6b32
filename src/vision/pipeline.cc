#include "vision/pipeline.h"

#include <cstdio>
#include <fstream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "vision/debug_draw.h"
#include "frame_format/frame_folder.h"

namespace kittwin::vision {

std::string WhyFrameShowsNothing(const PosedFrame& f) {
  size_t empty = 0, beyond = 0;
  for (const uint16_t d : f.frame.depth_mm) {
    empty += d == 0 ? 1 : 0;
    beyond += d == 0xFFFF ? 1 : 0;
  }
  const size_t n = f.frame.depth_mm.size();
  if (n > 0 && empty + beyond == n) {
    return "every pixel of the frame is " +
           std::string(beyond == n  ? "at 65535 mm (beyond the sensor's range)"
                       : empty == n ? "0 (no data)"
                                    : "0 (no data) or at 65535 mm (beyond range)");
  }
  const double down = -f.X_WC.linear().col(2).z();  // the camera axis' downward component
  if (down < 0.1) {
    return "the camera does not look down at the table plane (its axis points " +
           std::string(down <= 0 ? "up or level" : "nearly level") + ")";
  }
  return "";
}

VisionParams VisionParams::FromParamSet(const ParamSet& s) {
  VisionParams p;
  p.range = RangeFilter::Params::Read(s);
  p.edges = EdgeDetector::Params::Read(s);
  p.contours = ContourFinder::Params::Read(s);
  p.analysis = ContourAnalysis::Params::Read(s);
  p.pca = Pca::Params::Read(s);
  p.matcher = Matcher::Params::Read(s);
  p.icp = Icp::Params::Read(s);
  p.match_mode = ParseMatchMode(s.Choice("match_mode", "global", {"paper", "global"}));
  p.icp_mode = ParseIcpMode(s.Choice("icp_mode", "robust", {"paper", "robust"}));
  s.RejectUnknown();
  return p;
}

std::vector<Detection> DetectionResult::Of(ViewKind view) const {
  std::vector<Detection> out;
  for (const auto& d : detections)
    if (d.view == view) out.push_back(d);
  return out;
}

std::vector<Eigen::Vector2d> PlanarOutline(const Detection& d) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(d.contour_W.size());
  for (const auto& p : d.contour_W) out.push_back(p.head<2>());
  return out;
}

std::vector<std::vector<Eigen::Vector2d>> PlanarInner(const Detection& d) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (const auto& loop : d.inner_W) {
    std::vector<Eigen::Vector2d>& o = out.emplace_back();
    o.reserve(loop.size());
    for (const auto& p : loop) o.push_back(p.head<2>());
  }
  return out;
}

Pipeline::Pipeline(VisionParams p, std::shared_ptr<FrameDump> dump)
    : p_(std::move(p)), dump_(std::move(dump)) {}

void FrameDump::Frame(const PosedFrame& frame, const std::vector<ViewKind>& views,
                      const DetectionResult& r) {
  char name[64];
  std::snprintf(name, sizeof(name), "%04d_%s", frames_++,
                views.size() == 1 ? ToString(views[0]) : "both");
  const std::filesystem::path sub = dir_ / name;
  std::filesystem::create_directories(sub);
  frame_format::WriteFrameFolder(sub, frame);
  std::ofstream txt(sub / "detections.txt");
  for (const auto& d : r.detections) {
    txt << ToString(d.view) << " " << d.id << " centroid " << d.centroid_W.x() << " "
        << d.centroid_W.y() << " plane " << d.plane_z_W << " area " << d.area_m2 << "\n";
  }
  for (const auto& j : r.rejected) txt << "rejected " << j.rule << " " << j.detail << "\n";
}

void FrameDump::Icp(const Detection& object, const Detection& hole, const IcpResult& r) {
  char name[64];
  std::snprintf(name, sizeof(name), "icp_%04d_%d_%d", icps_++, object.id, hole.id);
  DebugSink(dir_).Save(name, DrawIcp(r));
}

DetectionResult Pipeline::Detect(const PosedFrame& frame, ViewKind view, DebugSink* debug,
                                 int first_id) const {
  return DetectViews(frame, {view}, debug, first_id);
}

DetectionResult Pipeline::DetectBoth(const PosedFrame& frame, DebugSink* debug) const {
  return DetectViews(frame, {ViewKind::kObjects, ViewKind::kHoles}, debug, 0);
}

DetectionResult Pipeline::DetectViews(const PosedFrame& frame, const std::vector<ViewKind>& views,
                                      DebugSink* debug, int first_id) const {
  const auto& K = frame.frame.K;
  if (K.width <= 0 || K.height <= 0 ||
      frame.frame.depth_mm.size() != static_cast<size_t>(K.width) * K.height) {
    throw InputError("vision: frame has " + std::to_string(frame.frame.depth_mm.size()) +
                     " depth pixels, expected width*height = " + std::to_string(K.width) + "x" +
                     std::to_string(K.height));
  }
  if (K.fx <= 0 || K.fy <= 0) throw InputError("vision: frame intrinsics fx, fy must be positive");
  const cv::Mat depth(K.height, K.width, CV_16UC1,
                      const_cast<uint16_t*>(frame.frame.depth_mm.data()));
  // The stages' frame-sized images live in per-thread buffers reused frame after frame (nothing
  // of a frame is carried to the next: every buffer is overwritten before it is read).
  thread_local RangeFilter::Result rf;
  thread_local EdgeDetector::Result ed;
  thread_local cv::Mat1b keep_of_filled;
  const RangeFilter range(p_.range);
  range.Apply(depth, K, rf);
  const EdgeDetector edges(p_.edges);
  edges.Apply(
      depth, rf.keep,
      [&](const cv::Mat1w& filled) {
        RangeFilter::InRange(filled, K, rf.near_mm, rf.far_mm, keep_of_filled);
        return keep_of_filled;
      },
      ed);
  const ContourFinder finder(p_.contours);
  const ContourAnalysis analysis(p_.analysis, Pca(p_.pca));
  DetectionResult out;
  out.first_range_m = rf.first_range_m;
  out.kept_pixels = rf.kept;
  int id = first_id;
  cv::Mat base;
  if (debug) {
    base = DepthPicture(depth);
    const std::string tag = views.size() == 1 ? ToString(views[0]) : "frame";
    debug->Save(tag + "_1_edges_raw", ed.raw);
    debug->Save(tag + "_2_edges_cleaned", ed.cleaned);
    debug->Save(tag + "_3_filtered_cloud", DepthPicture(depth, rf.keep));
    debug->Save(tag + "_4_edges_kept", ed.kept);
  }
  for (ViewKind view : views) {
    const auto cands = finder.Find(ed.kept, ed.depth_filled, rf.keep, K, frame.X_WC, view);
    auto res = analysis.Analyse(cands, K, frame.X_WC, view, id);
    id += static_cast<int>(res.detections.size());
    if (debug) {
      cv::Mat pic;
      cv::cvtColor(ed.kept, pic, cv::COLOR_GRAY2BGR);
      pic = pic * 0.5;
      DrawDetections(pic, res.detections, res.rejected);
      debug->Save(std::string(ToString(view)) + "_5_contours", pic);
      debug->SetBase(view, base);
      debug->SetDetections(view, res.detections);
      if (view == ViewKind::kObjects) {
        cv::Mat pca = base.clone();
        DrawPca(pca, res.detections, K, frame.X_WC);
        debug->Save("objects_6_pca", pca);
      }
    }
    for (auto& d : res.detections) out.detections.push_back(std::move(d));
    for (auto& r : res.rejected) out.rejected.push_back(std::move(r));
  }
  if (dump_) dump_->Frame(frame, views, out);
  return out;
}

MatchResult Pipeline::Match(const std::vector<Detection>& objects,
                            const std::vector<Detection>& holes, MatchMode mode,
                            DebugSink* debug) const {
  MatchResult r = Matcher(p_.matcher).Match(objects, holes, mode);
  if (debug) {
    cv::Mat ob = debug->Base(ViewKind::kObjects), hb = debug->Base(ViewKind::kHoles);
    if (ob.empty()) ob = hb;
    if (hb.empty()) hb = ob;
    if (!ob.empty()) {
      const bool same = ob.data == hb.data || (ob.size() == hb.size() && cv::norm(ob, hb) == 0);
      debug->Save("matches", DrawMatches(ob, objects, hb, holes, r, same));
    }
  }
  return r;
}

Axis Pipeline::PrincipalAxis(const Detection& d) const {
  return Pca(p_.pca).Compute(PlanarOutline(d));
}

IcpResult Pipeline::HoleRotation(const Detection& object, const Detection& hole, IcpMode mode,
                                 DebugSink* debug) const {
  IcpResult r = Icp(p_.icp).Align(PlanarOutline(object), PlanarOutline(hole), mode,
                                  PlanarInner(object), PlanarInner(hole));
  DrawHoleRotation(object, hole, r, debug);
  return r;
}

std::vector<IcpResult> Pipeline::HoleRotations(
    const std::vector<std::pair<const Detection*, const Detection*>>& pairs, IcpMode mode,
    DebugSink* debug) const {
  std::vector<IcpResult> out(pairs.size());
  const Icp icp(p_.icp);
  cv::parallel_for_(cv::Range(0, static_cast<int>(pairs.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      const Detection &o = *pairs[i].first, &h = *pairs[i].second;
      out[i] = icp.Align(PlanarOutline(o), PlanarOutline(h), mode, PlanarInner(o), PlanarInner(h));
    }
  });
  for (size_t i = 0; i < pairs.size(); ++i)
    DrawHoleRotation(*pairs[i].first, *pairs[i].second, out[i], debug);
  return out;
}

void Pipeline::DrawHoleRotation(const Detection& object, const Detection& hole,
                                const IcpResult& r, DebugSink* debug) const {
  if (debug) {
    debug->Save("icp_" + std::to_string(object.id) + "_" + std::to_string(hole.id), DrawIcp(r));
  }
  // With a frame dump every ICP the caller asks for is drawn there too.
  if (dump_) dump_->Icp(object, hole, r);
}

}  // namespace kittwin::vision
