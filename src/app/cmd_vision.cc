// `kittwin vision`: the paper's vision pipeline on recorded or rendered frames. Reads
// depth.png + camera.json (objects and, in the same frame or a second one, holes), writes
// OUT/detections.json and, with --debug, the pictures of the paper's Figures 4-10. Bad input
// (a broken PNG or JSON, an unknown vision: key in --scene) exits 2.
#include <nlohmann/json.hpp>

#include "app/command.h"
#include "common/error.h"
#include "common/file_io.h"
#include "frame_format/frame_folder.h"
#include "vision/pipeline.h"
#if __has_include("scene/scene.h")
#include "scene/scene.h"
#define KITTWIN_VISION_HAS_SCENE 1
#endif

namespace kittwin::app {
namespace {

struct VisionOptions {
  std::string depth, camera, holes, holes_camera, out, scene, match_mode, icp_mode;
  bool debug = false;
};

nlohmann::json ToJson(const vision::Detection& d) {
  nlohmann::json j;
  j["id"] = d.id;
  j["view"] = vision::ToString(d.view);
  j["centroid_W"] = {d.centroid_W.x(), d.centroid_W.y(), d.centroid_W.z()};
  j["centroid_px"] = {d.centroid_px.x, d.centroid_px.y};
  j["area_m2"] = d.area_m2;
  j["angle_rad"] = d.angle_rad;
  j["has_axis"] = d.has_axis;
  j["plane_z_W"] = d.plane_z_W;
  j["step_m"] = d.step_m;
  j["hu"] = std::vector<double>(d.hu.begin(), d.hu.end());
  return j;
}

int RunVision(const VisionOptions& o) {
  ParamSet section("vision");
#ifdef KITTWIN_VISION_HAS_SCENE
  if (!o.scene.empty()) section = scene::LoadScene(o.scene).vision;
#else
  if (!o.scene.empty()) throw InputError("--scene: this build has no scene loader");
#endif
  vision::VisionParams params = vision::VisionParams::FromParamSet(section);
  if (!o.match_mode.empty()) params.match_mode = vision::ParseMatchMode(o.match_mode);
  if (!o.icp_mode.empty()) params.icp_mode = vision::ParseIcpMode(o.icp_mode);
  if (o.holes.empty() != o.holes_camera.empty()) {
    throw InputError("--holes and --holes-camera must be given together");
  }
  const PosedFrame objects_frame = frame_format::ReadPosedFrame(o.depth, o.camera);
  EnsureDirectory(o.out);
  std::unique_ptr<vision::DebugSink> sink;
  if (o.debug) sink = std::make_unique<vision::DebugSink>(o.out);
  const vision::Pipeline pipe(params, VisionFrameDumpFromEnvironment());
  vision::DetectionResult found;
  PosedFrame holes_frame = objects_frame;
  if (o.holes.empty()) {
    found = pipe.DetectBoth(objects_frame, sink.get());
  } else {
    holes_frame = frame_format::ReadPosedFrame(o.holes, o.holes_camera);
    found = pipe.Detect(objects_frame, vision::ViewKind::kObjects, sink.get());
    auto h = pipe.Detect(holes_frame, vision::ViewKind::kHoles, sink.get(),
                         static_cast<int>(found.detections.size()));
    for (auto& d : h.detections) found.detections.push_back(std::move(d));
    for (auto& r : h.rejected) found.rejected.push_back(std::move(r));
  }
  const auto objects = found.Of(vision::ViewKind::kObjects);
  const auto holes = found.Of(vision::ViewKind::kHoles);
  const vision::MatchResult m = pipe.Match(objects, holes, params.match_mode, sink.get());

  nlohmann::json j;
  j["contours"] = nlohmann::json::array();
  for (const auto& d : found.detections) j["contours"].push_back(ToJson(d));
  j["matches"] = nlohmann::json::array();
  // Every match's ICP at once (spread over the cores), then the entries in match order.
  std::vector<std::pair<const vision::Detection*, const vision::Detection*>> pairs;
  std::vector<int> pair_of(m.matches.size(), -1);
  for (size_t k = 0; k < m.matches.size(); ++k) {
    const vision::Detection* od = nullptr;
    const vision::Detection* hd = nullptr;
    for (const auto& d : objects)
      if (d.id == m.matches[k].object) od = &d;
    for (const auto& d : holes)
      if (d.id == m.matches[k].hole) hd = &d;
    if (od && hd) {
      pair_of[k] = static_cast<int>(pairs.size());
      pairs.emplace_back(od, hd);
    }
  }
  const std::vector<vision::IcpResult> icp = pipe.HoleRotations(pairs, params.icp_mode, sink.get());
  for (size_t k = 0; k < m.matches.size(); ++k) {
    const auto& mt = m.matches[k];
    nlohmann::json e{{"object", mt.object}, {"hole", mt.hole}, {"cost", mt.cost}};
    if (pair_of[k] >= 0) {
      const vision::IcpResult& r = icp[pair_of[k]];
      e["rotation_rad"] = r.angle_rad;
      e["icp_rms_m"] = r.rms_m;
      e["symmetric"] = r.symmetric;
    }
    j["matches"].push_back(e);
  }
  j["pairs"] = nlohmann::json::array();
  for (const auto& p : m.pairs) {
    j["pairs"].push_back({{"object", p.object},
                          {"hole", p.hole},
                          {"hu_distance", p.hu_distance},
                          {"area_ratio", p.area_ratio},
                          {"area_ok", p.area_ok},
                          {"cost", p.cost}});
  }
  j["rejected"] = nlohmann::json::array();
  for (const auto& r : found.rejected) {
    j["rejected"].push_back({{"view", vision::ToString(r.view)}, {"rule", r.rule},
                             {"detail", r.detail}});
  }
  j["match_mode"] = vision::ToString(params.match_mode);
  j["icp_mode"] = vision::ToString(params.icp_mode);
  WriteFileAtomic(std::filesystem::path(o.out) / "detections.json", j.dump(2) + "\n");
  // Say why a view found nothing, when the frame itself explains it.
  const std::string why_objects =
      objects.empty() ? vision::WhyFrameShowsNothing(objects_frame) : "";
  const std::string why_holes = holes.empty() ? vision::WhyFrameShowsNothing(holes_frame) : "";
  if (!why_objects.empty())
    std::fprintf(stderr, "kittwin vision: no objects: %s\n", why_objects.c_str());
  if (!why_holes.empty() && (why_holes != why_objects || !o.holes.empty()))
    std::fprintf(stderr, "kittwin vision: no holes: %s\n", why_holes.c_str());
  std::printf("vision: %zu objects, %zu holes, %zu matches (%s), %zu rejected -> %s\n",
              objects.size(), holes.size(), m.matches.size(), vision::ToString(params.match_mode),
              found.rejected.size(), (std::filesystem::path(o.out) / "detections.json").c_str());
  return 0;
}

KITTWIN_COMMAND(vision, "vision", "Detect parts and pockets in depth frames and match them",
                [](CLI::App& app) -> RunFn {
                  auto o = std::make_shared<VisionOptions>();
                  app.add_option("--depth", o->depth, "depth.png (16-bit mm)")->required();
                  app.add_option("--camera", o->camera, "camera.json")->required();
                  app.add_option("--holes", o->holes, "depth.png of the box view");
                  app.add_option("--holes-camera", o->holes_camera, "camera.json of the box view");
                  app.add_option("--out", o->out, "output directory")->required();
                  app.add_option("--scene", o->scene, "scene file whose vision: section to use");
                  app.add_option("--match-mode", o->match_mode, "paper | global");
                  app.add_option("--icp-mode", o->icp_mode, "paper | robust");
                  app.add_flag("--debug", o->debug, "write the pictures of Figures 4-10");
                  return [o] { return RunVision(*o); };
                });

}  // namespace
}  // namespace kittwin::app
