// `kittwin validate --scene FILE [--strategy S] [--seed N]`: loads a scene strictly, prints what it
// holds (parts, box and pockets, camera, areas, views, stage parameters), then runs every check a
// benchmark run makes before its first iteration (bench::CheckSceneForRun), for both strategies
// unless one is named. A bad scene is an InputError: its message (file, key, value) goes to
// stderr and the exit code is 2.
#include <cmath>
#include <cstdio>
#include <string>

#include "app/command.h"
#include "bench/bench_cli.h"
#include "geometry/mesh_builders.h"
#include "geometry/polygon_ops.h"
#include "scene/scene.h"

#ifdef KITTWIN_HAVE_SIM_BENCH
#include "bench/scene_check.h"
#endif

namespace kittwin::app {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

double YawDeg(const Pose& X) { return Yaw(X) * kRadToDeg; }

void PrintParams(const char* name, const ParamSet& p) {
  std::printf("  %-9s", name);
  if (p.values().empty()) std::printf(" (none: defaults)");
  for (const auto& [k, v] : p.values()) std::printf(" %s=%s", k.c_str(), v.c_str());
  std::printf("\n");
}

RunFn SetupValidate(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto strategy = std::make_shared<std::string>();
  auto seed_text = std::make_shared<std::string>();
  auto parts = std::make_shared<std::string>();
  app.add_option("--scene", *file, "Scene file (YAML)")->required();
  app.add_option("--parts", *parts, "Part-set file to run the cell with instead of the scene's (the box is made for it)");
  app.add_option("--strategy", *strategy, "Check for this strategy only (default: both)")
      ->check(CLI::IsMember({"paper", "improved"}));
  app.add_option("--seed", *seed_text, "Check the layout of this seed (default: the scene's)");
  return [file, strategy, seed_text, parts]() {
    scene::LoadOptions lo;
    lo.part_set = *parts;
    const scene::Scene s = scene::LoadScene(*file, lo);
    const uint64_t seed = seed_text->empty() ? s.seed : bench::ParseSeed(*seed_text);
    std::printf("scene %s (%s): seed %llu, %d iterations, backend %s\n", s.name.c_str(),
                s.file.string().c_str(), static_cast<unsigned long long>(s.seed), s.iterations,
                s.backend.c_str());
    const Eigen::Vector3d rb = s.X_WR.translation();
    std::printf("robot: base at (%.3f, %.3f, %.3f) m, yaw %.1f deg\n  arm %s\n  gripper %s\n",
                rb.x(), rb.y(), rb.z(), YawDeg(s.X_WR), s.arm_urdf.string().c_str(),
                s.gripper_urdf.string().c_str());
    const Eigen::Vector3d t = s.table.X_WT.translation();
    std::printf("table: %.2f x %.2f x %.3f m, top centre (%.3f, %.3f, %.3f) m\n",
                s.table.size_m.x(), s.table.size_m.y(), s.table.size_m.z(), t.x(), t.y(), t.z());
    std::printf("parts (%zu, %s):\n", s.parts.size(),
                s.part_set_file.empty() ? "inline" : s.part_set_file.string().c_str());
    for (const scene::PartSpec& p : s.parts) {
      const geometry::PrincipalAxes ax = geometry::ComputePrincipalAxes(p.footprint);
      const Eigen::AlignedBox2d b = geometry::Bounds(p.footprint);
      std::printf(
          "  %-14s %5.1f x %5.1f mm (bounds), minor width %5.1f mm, area %6.0f mm^2, "
          "height %4.1f mm, %6.1f g, friction %.2f, %zu holes, %zu convex pieces%s\n",
          p.name.c_str(), b.sizes().x() * 1000, b.sizes().y() * 1000, ax.minor_width_m * 1000,
          geometry::Area(p.footprint) * 1e6, p.height_m * 1000, p.mass_kg * 1000, p.friction,
          p.footprint.holes.size(), p.pieces.size(),
          p.rotationally_symmetric ? ", rotationally symmetric" : "");
    }
    const scene::BoxSpec& box = s.box;
    std::printf(
        "box: %.1f x %.1f x %.1f mm plate, clearance %.2f mm (%.3f a side), depth %.2f x "
        "height, walls >= %.1f mm, floor %.1f mm, %zu collision prisms, %zu mesh triangles\n",
        box.size_m.x() * 1000, box.size_m.y() * 1000, box.size_m.z() * 1000, box.clearance_m * 1000,
        box.clearance_m * 500, box.depth_fraction, box.wall_m * 1000, box.floor_m * 1000,
        box.pieces.size(), box.mesh.triangles.size());
    for (const scene::Pocket& k : box.pockets) {
      const Eigen::Vector3d c = k.X_BH.translation();
      std::printf(
          "  pocket for %-14s at (%7.1f, %7.1f) mm, yaw %6.1f deg, depth %4.1f mm, "
          "area %6.0f mm^2, %zu outline points\n",
          s.parts[k.part].name.c_str(), c.x() * 1000, c.y() * 1000, YawDeg(k.X_BH),
          k.depth_m * 1000, geometry::Area(k.outline) * 1e6, k.outline.outer.size());
    }
    auto area = [](const char* name, const scene::Area& a) {
      std::printf("%s: x [%.3f, %.3f] m, y [%.3f, %.3f] m, yaw [%.1f, %.1f] deg\n", name,
                  a.min_xy.x(), a.max_xy.x(), a.min_xy.y(), a.max_xy.y(), a.yaw_min_rad * kRadToDeg,
                  a.yaw_max_rad * kRadToDeg);
    };
    area("parts area", s.parts_area);
    area("box area", s.box_area);
    const scene::CameraSpec& c = s.camera;
    const Eigen::Vector3d m = c.X_FC.translation();
    std::printf(
        "camera: %dx%d px, fx %.1f fy %.1f cx %.1f cy %.1f px (field of view %.1f x %.1f "
        "deg), mount X_FC (%.3f, %.3f, %.3f) m, range %.2f-%.2f m, baseline %.3f m\n",
        c.K.width, c.K.height, c.K.fx, c.K.fy, c.K.cx, c.K.cy,
        2 * std::atan(0.5 * c.K.width / c.K.fx) * kRadToDeg,
        2 * std::atan(0.5 * c.K.height / c.K.fy) * kRadToDeg, m.x(), m.y(), m.z(), c.min_range_m,
        c.max_range_m, c.baseline_m);
    std::printf("  noise %s: quantization %s, axial %s, lateral %s, shadows %s\n",
                c.noise.enabled ? "on" : "off", c.noise.quantization ? "on" : "off",
                c.noise.axial ? "on" : "off", c.noise.lateral ? "on" : "off",
                c.noise.shadows ? "on" : "off");
    std::printf("views (%zu):\n", s.views.size());
    for (const scene::View& v : s.views) {
      const Eigen::Vector3d e = v.X_WC.translation();
      const Eigen::Vector3d z = v.X_WC.linear().col(2);
      const double along = std::abs(z.z()) > 1e-9 ? (e.z() - s.table_top_z()) / -z.z() : 0;
      std::printf(
          "  %-15s eye (%.3f, %.3f, %.3f) m, looking (%.2f, %.2f, %.2f), table at %.3f m "
          "along the axis\n",
          v.name.c_str(), e.x(), e.y(), e.z(), z.x(), z.y(), z.z(), along);
    }
    std::printf("parameters (checked by their stages):\n");
    PrintParams("vision", s.vision);
    PrintParams("strategy", s.strategy);
    PrintParams("planning", s.planning);
    PrintParams("physics", s.physics);
    PrintParams("hardware", s.hardware);
#ifdef KITTWIN_HAVE_SIM_BENCH
    for (const char* st : {"paper", "improved"}) {
      if (!strategy->empty() && *strategy != st) continue;
      bench::CheckSceneForRun(s, st, seed);
      std::printf("checked for a run of --strategy %s, seed %llu: parameters, URDFs, the views "
                  "and the reach of the areas, iteration 0's layout\n",
                  st, static_cast<unsigned long long>(seed));
    }
#endif
    std::printf("ok\n");
    return 0;
  };
}

}  // namespace

KITTWIN_COMMAND(validate, "validate", "Load a scene strictly and print what it holds", SetupValidate);

}  // namespace kittwin::app
