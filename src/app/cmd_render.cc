// `kittwin render`: lays out a scene as benchmark iteration N does, renders the synthetic Carmine
// from a named view or a given camera pose and writes the frame files (depth.png, color.png,
// camera.json, truth.json, cloud.ply). Layout stream: Rng::ForIteration(scene.seed, N)
// .Derive("layout"); sensor stream: .Derive("sensor"). Bad options -> InputError (exit 2).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.h"
#include "common/error.h"
#include "common/pose.h"
#include "common/rng.h"
#include "sim/sim_camera.h"
#include "render/frame_writer.h"
#include "render/renderer.h"
#include "render/sensor_model.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace kittwin::app {
namespace {

struct RenderArgs {
  std::string scene, parts;
  uint64_t iteration = 0;
  std::string view;
  std::string camera_pose;
  std::string noise;
  std::string out;
  bool preview = false;
  bool no_arm = false;
};

Pose ParseCameraPose(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      const double x = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(x)) throw std::invalid_argument(item);
      v.push_back(x);
    } catch (const std::exception&) {
      throw InputError("--camera-pose: '" + item + "' in '" + text +
                       "' is not a finite number (expected x,y,z,roll,pitch,yaw in m and rad)");
    }
  }
  if (v.size() != 6)
    throw InputError("--camera-pose: '" + text + "' has " + std::to_string(v.size()) +
                     " numbers, expected 6: x,y,z,roll,pitch,yaw (m, rad)");
  return PoseFromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]);
}

int Run(const RenderArgs& a) {
  scene::LoadOptions lo;
  lo.part_set = a.parts;
  const scene::Scene scene = scene::LoadScene(a.scene, lo);
  if (a.view.empty() == a.camera_pose.empty())
    throw InputError(
        "render: give exactly one of --view NAME or --camera-pose x,y,z,roll,pitch,yaw");
  Pose X_WC;
  std::string where;
  if (!a.view.empty()) {
    const scene::View* view = scene.FindView(a.view);
    if (!view) {
      std::string names;
      for (const auto& v : scene.views) names += (names.empty() ? "" : ", ") + v.name;
      throw InputError(a.scene + ": no view named '" + a.view + "' (views: " + names + ")");
    }
    X_WC = view->X_WC;
    where = "view " + a.view;
  } else {
    X_WC = ParseCameraPose(a.camera_pose);
    where = "camera pose " + a.camera_pose;
  }
  render::SensorSpec spec;
  spec.min_range_m = scene.camera.min_range_m;
  spec.max_range_m = scene.camera.max_range_m;
  spec.baseline_m = scene.camera.baseline_m;
  spec.noise = scene.camera.noise.enabled;
  spec.quantization = scene.camera.noise.quantization;
  spec.axial = scene.camera.noise.axial;
  spec.lateral = scene.camera.noise.lateral;
  spec.shadows = scene.camera.noise.shadows;
  if (a.noise == "on") spec.noise = true;
  if (a.noise == "off") spec.noise = false;

  // Iteration N of the benchmark: the same layout stream as bench uses.
  const Rng iteration = Rng::ForIteration(scene.seed, a.iteration);
  Rng layout_rng = iteration.Derive("layout");
  const scene::Layout layout = scene::SampleLayout(scene, layout_rng);

  // The cell as the camera sees it, from the physics world's visual bodies (what the simulated
  // camera renders): table, box, parts and, placed by the UR10's IK so that the flange carries
  // the camera to X_WC, the arm and gripper.
  const sim::CameraPlacement cell =
      sim::PlaceCameraInCell(scene, layout, X_WC, /*with_arm=*/!a.no_arm);
  const std::vector<render::PosedMesh> meshes = sim::PosedMeshes(*cell.world);

  render::Renderer renderer;
  const render::SensorModel model(spec);
  Rng sensor_rng = iteration.Derive("sensor");
  PosedFrame frame;
  frame.X_WC = X_WC;
  frame.frame = render::CaptureCarmine(renderer, model, meshes, X_WC, scene.camera.K, sensor_rng);

  render::FrameTruth truth;
  for (size_t i = 0; i < scene.parts.size(); ++i)
    truth.parts.push_back({scene.parts[i].name, layout.X_WP[i]});
  truth.X_WB = layout.X_WB;
  for (const auto& pocket : scene.box.pockets)
    truth.pockets.push_back({pocket.part, layout.X_WB * pocket.X_BH});
  render::WriteFrame(a.out, frame);
  render::WriteTruth(a.out, truth);
  if (a.preview)
    render::WriteDepthPreview(std::filesystem::path(a.out) / "depth_preview.png", frame.frame);

  size_t valid = 0;
  for (uint16_t d : frame.frame.depth_mm) valid += d != 0;
  std::printf("render: %s, iteration %llu of seed %llu, noise %s: %zu of %zu pixels with depth\n",
              where.c_str(), static_cast<unsigned long long>(a.iteration),
              static_cast<unsigned long long>(scene.seed), spec.noise ? "on" : "off", valid,
              frame.frame.depth_mm.size());
  std::printf("render: %s\n", cell.note.c_str());
  std::printf("render: wrote %s/{depth.png,color.png,camera.json,truth.json,cloud.ply}\n",
              a.out.c_str());
  return 0;
}

RunFn SetupRender(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  app.add_option("--scene", args->scene, "Scene file (YAML)")->required();
  app.add_option("--parts", args->parts, "Part-set file to run the cell with instead of the scene's (the box is made for it)");
  app.add_option("--seed", args->iteration,
                 "Benchmark iteration N whose layout is rendered (default 0)");
  app.add_option("--view", args->view, "A named view of the scene (e.g. parts_overview)");
  app.add_option("--camera-pose", args->camera_pose,
                 "Camera pose X_WC as x,y,z,roll,pitch,yaw (m, rad; OpenCV camera frame)");
  app.add_option("--noise", args->noise, "Sensor noise on or off (default: the scene's)")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--out", args->out, "Output directory")->required();
  app.add_flag("--no-arm", args->no_arm, "Leave the arm and gripper out (camera stands free)");
  app.add_flag("--preview", args->preview, "Also write depth_preview.png (8-bit, for people)");
  return [args] { return Run(*args); };
}

}  // namespace

KITTWIN_COMMAND(render, "render",
                "Render the synthetic Carmine's depth and colour of a scene layout to frame files",
                SetupRender);

}  // namespace kittwin::app
