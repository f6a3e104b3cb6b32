#include "scene/scene.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "common/units.h"
#include "geometry/polygon_ops.h"
#include "scene/calibration_section.h"
#include "scene/kitting_box.h"
#include "scene/part_entry.h"
#include "scene/parts.h"
#include "scene/yaml_reader.h"

namespace kittwin::scene {
namespace {


Area ReadArea(const YamlReader& r) {
  Area a;
  const std::vector<double> x = r.Doubles("x_m", 2, -5.0, 5.0);
  const std::vector<double> y = r.Doubles("y_m", 2, -5.0, 5.0);
  const std::vector<double> yaw = r.Doubles("yaw_deg", 2, -360.0, 360.0);
  if (!(x[0] < x[1])) r.Fail("x_m", "must be [min, max] with min < max");
  if (!(y[0] < y[1])) r.Fail("y_m", "must be [min, max] with min < max");
  if (!(yaw[0] <= yaw[1])) r.Fail("yaw_deg", "must be [min, max] with min <= max");
  if (yaw[1] - yaw[0] > 360.0) r.Fail("yaw_deg", "spans more than 360 degrees");
  a.min_xy = {x[0], y[0]};
  a.max_xy = {x[1], y[1]};
  a.yaw_min_rad = yaw[0] * kDeg;
  a.yaw_max_rad = yaw[1] * kDeg;
  r.RejectUnknown();
  return a;
}

// Camera pose from an eye point, a target and an image-up hint (OpenCV frame: z to the target,
// y down in the image, so -y follows the hint as closely as possible).
Pose LookAt(const YamlReader& v) {
  const std::vector<double> e = v.Doubles("eye_m", 3, -5.0, 5.0);
  const std::vector<double> t = v.Doubles("target_m", 3, -5.0, 5.0);
  const std::vector<double> u = v.Doubles("image_up", 3, -1e3, 1e3);
  const Eigen::Vector3d eye(e[0], e[1], e[2]), target(t[0], t[1], t[2]), up(u[0], u[1], u[2]);
  const Eigen::Vector3d dir = target - eye;
  if (dir.norm() < 1e-6) v.Fail("target_m", "coincides with eye_m");
  const Eigen::Vector3d z = dir.normalized();
  const Eigen::Vector3d up_perp = up - up.dot(z) * z;
  if (up.norm() < 1e-9 || up_perp.norm() < 1e-6 * up.norm()) {
    v.Fail("image_up", "is zero or parallel to the viewing direction");
  }
  const Eigen::Vector3d y = -up_perp.normalized();
  const Eigen::Vector3d x = y.cross(z);
  Pose X = Pose::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = eye;
  return X;
}

// Largest x and y extents of a w x h rectangle turned by any yaw in [lo, hi].
Eigen::Vector2d TurnedExtents(double w, double h, double lo, double hi) {
  Eigen::Vector2d ext = Eigen::Vector2d::Zero();
  const int n = 180;
  for (int k = 0; k <= n; ++k) {
    const double yaw = lo + (hi - lo) * k / n;
    const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
    ext = ext.cwiseMax(Eigen::Vector2d(c * w + s * h, s * w + c * h));
  }
  return ext;
}

}  // namespace

const View* Scene::FindView(const std::string& name) const {
  for (const View& v : views)
    if (v.name == name) return &v;
  return nullptr;
}

Scene LoadScene(const std::filesystem::path& path) { return LoadScene(path, LoadOptions{}); }

Scene LoadScene(const std::filesystem::path& path, const LoadOptions& options) {
  const YamlReader root = YamlReader::Open(path);
  Scene s;
  s.file = path;
  s.name = root.String("name");
  root.StringOr("description", "");
  s.seed = root.UInt64("seed");
  s.iterations = root.Int("iterations", 1, 1000000);
  s.backend = root.Choice("backend", {"sim", "real"});

  {
    const YamlReader robot = root.Map("robot");
    if (options.require_urdfs) {
      s.arm_urdf = robot.ExistingFile("arm_urdf");
      s.gripper_urdf = robot.ExistingFile("gripper_urdf");
    } else {
      s.arm_urdf = robot.PathValue("arm_urdf");
      s.gripper_urdf = robot.PathValue("gripper_urdf");
    }
    s.X_WR = robot.XyzRpy("base_xyz_m", "base_rpy_deg", 5.0);
    robot.RejectUnknown();
  }
  {
    const YamlReader table = root.Map("table");
    const std::vector<double> size = table.Doubles("size_m", 3, 0.01, 10.0);
    s.table.size_m = Eigen::Vector3d(size[0], size[1], size[2]);
    const std::vector<double> c = table.Doubles("top_centre_m", 3, -5.0, 5.0);
    s.table.X_WT = PoseFromXyzRpy(c[0], c[1], c[2], 0, 0, 0);
    table.RejectUnknown();
  }

  // Parts: a part-set file or an inline list, not both.
  if (root.Has("part_set") == root.Has("parts")) {
    if (root.Has("parts")) root.Fail("parts", "cannot be given together with 'part_set'");
    throw InputError(root.Where() +
                     ": (top level): required key 'part_set' (a part-set file) or "
                     "'parts' (a list) is missing");
  }
  if (!options.part_set.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(options.part_set, ec))
      throw InputError("option --parts: value '" + options.part_set.string() +
                       "' is not a readable file");
    root.Touch("part_set");
    root.Touch("parts");
    s.part_set_file = options.part_set;
    s.parts = LoadPartSet(options.part_set);
  } else if (root.Has("part_set")) {
    s.part_set_file = root.ExistingFile("part_set").lexically_normal();
    s.parts = LoadPartSet(s.part_set_file);
  } else {
    s.parts = ReadPartList(root.Sequence("parts"));
  }

  s.parts_area = ReadArea(root.Map("parts_area"));
  s.box_area = ReadArea(root.Map("box_area"));

  {
    const YamlReader b = root.Map("box");
    BoxOptions o;
    o.clearance_m = b.Double("clearance_mm", 0.0, 50.0) / 1000.0;
    o.depth_fraction = b.Double("depth_fraction", 0.05, 0.95);
    o.wall_m = b.Double("wall_mm", 2.0, 100.0) / 1000.0;
    o.floor_m = b.Double("floor_mm", 2.0, 100.0) / 1000.0;
    o.arc_tolerance_m = b.DoubleOr("arc_tolerance_mm", 0.05, 0.001, 0.5) / 1000.0;
    o.simplify_tolerance_m = b.DoubleOr("simplify_tolerance_mm", 0.05, 0.0, 0.5) / 1000.0;
    o.tile_m = b.DoubleOr("tile_mm", 0.0, 0.0, 500.0) / 1000.0;
    o.align_pockets = b.BoolOr("align_pockets", true);
    b.RejectUnknown();
    s.box = MakeKittingBox(s.parts, o);
  }

  {
    const YamlReader c = root.Map("camera");
    CameraSpec& cam = s.camera;
    c.Expect({"width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px"});
    cam.K.width = c.Int("width_px", 16, 8192);
    cam.K.height = c.Int("height_px", 16, 8192);
    cam.K.fx = c.Double("fx_px", 10.0, 1e5);
    cam.K.fy = c.Double("fy_px", 10.0, 1e5);
    cam.K.cx = c.Double("cx_px", 0.0, cam.K.width);
    cam.K.cy = c.Double("cy_px", 0.0, cam.K.height);
    cam.X_FC = c.XyzRpy("mount_xyz_m", "mount_rpy_deg", 1.0);
    cam.min_range_m = c.Double("min_range_m", 0.05, 20.0);
    cam.max_range_m = c.Double("max_range_m", 0.05, 20.0);
    if (!(cam.max_range_m > cam.min_range_m))
      c.Fail("max_range_m", "must exceed min_range_m (" + NumberText(cam.min_range_m) + ")");
    cam.baseline_m = c.Double("baseline_m", 0.0, 1.0);
    if (c.Has("calibration_file")) cam.calibration_file = c.ExistingFile("calibration_file");
    const YamlReader n = c.Map("noise");
    cam.noise.enabled = n.Bool("enabled");
    cam.noise.quantization = n.Bool("quantization");
    cam.noise.axial = n.Bool("axial");
    cam.noise.lateral = n.Bool("lateral");
    cam.noise.shadows = n.Bool("shadows");
    n.RejectUnknown();
    c.RejectUnknown();
  }

  {
    const YamlReader views = root.Sequence("views");
    for (size_t i = 0; i < views.size(); ++i) {
      const YamlReader v = views.Element(i);
      if (!v.node().IsMap()) v.FailHere("is not a map of view keys");
      View view;
      view.name = v.String("name");
      if (view.name.empty()) v.Fail("name", "is empty");
      if (s.FindView(view.name) != nullptr) v.Fail("name", "is used by another view too");
      view.X_WC = LookAt(v);
      v.RejectUnknown();
      s.views.push_back(view);
    }
  }

  auto section = [&](const char* key, ParamSet& out) {
    out = ParamSet(path.string() + ": " + key);
    if (!root.Has(key)) {
      root.Touch(key);
      return;
    }
    const YamlReader r = root.Map(key);
    FlattenInto(r, out);
  };
  section("vision", s.vision);
  section("strategy", s.strategy);
  section("planning", s.planning);
  section("physics", s.physics);
  section("hardware", s.hardware);
  ReadCalibrationSection(root, s);
  ReadErrorSection(root, s);
  root.RejectUnknown();

  // Cross checks: the areas lie on the table, do not overlap, and can hold what goes there.
  const Eigen::Vector3d t = s.table.X_WT.translation();
  const Eigen::Vector2d table_lo = t.head<2>() - 0.5 * s.table.size_m.head<2>();
  const Eigen::Vector2d table_hi = t.head<2>() + 0.5 * s.table.size_m.head<2>();
  auto on_table = [&](const Area& a, const char* key) {
    if ((a.min_xy.array() < table_lo.array() - 1e-9).any() ||
        (a.max_xy.array() > table_hi.array() + 1e-9).any()) {
      throw InputError(path.string() + ": " + key + ": the area [" + NumberText(a.min_xy.x()) + ", " +
                       NumberText(a.max_xy.x()) + "] x [" + NumberText(a.min_xy.y()) + ", " + NumberText(a.max_xy.y()) +
                       "] m is not on the table");
    }
  };
  on_table(s.parts_area, "parts_area");
  on_table(s.box_area, "box_area");
  const Eigen::AlignedBox2d parts_box(s.parts_area.min_xy, s.parts_area.max_xy);
  const Eigen::AlignedBox2d box_box(s.box_area.min_xy, s.box_area.max_xy);
  if (!parts_box.intersection(box_box).isEmpty() &&
      (parts_box.intersection(box_box).sizes().array() > 1e-9).all()) {
    const Eigen::AlignedBox2d o = parts_box.intersection(box_box);
    throw InputError(path.string() + ": box_area: overlaps parts_area in [" + NumberText(o.min().x()) +
                     ", " + NumberText(o.max().x()) + "] x [" + NumberText(o.min().y()) + ", " +
                     NumberText(o.max().y()) + "] m (parts would be laid under the box)");
  }
  const Eigen::Vector2d box_ext = TurnedExtents(s.box.size_m.x(), s.box.size_m.y(),
                                                s.box_area.yaw_min_rad, s.box_area.yaw_max_rad);
  const Eigen::Vector2d box_room = s.box_area.max_xy - s.box_area.min_xy;
  if ((box_ext.array() > box_room.array()).any()) {
    throw InputError(path.string() + ": box_area: the " + NumberText(s.box.size_m.x() * 1000) + " x " +
                     NumberText(s.box.size_m.y() * 1000) + " mm plate, turned within yaw_deg, needs " +
                     NumberText(box_ext.x()) + " x " + NumberText(box_ext.y()) + " m but the area is " +
                     NumberText(box_room.x()) + " x " + NumberText(box_room.y()) + " m");
  }
  for (size_t i = 0; i < s.parts.size(); ++i) {
    const Eigen::AlignedBox2d b = geometry::Bounds(s.parts[i].footprint);
    const double r =
        std::max({b.min().norm(), b.max().norm(), Eigen::Vector2d(b.min().x(), b.max().y()).norm(),
                  Eigen::Vector2d(b.max().x(), b.min().y()).norm()});
    const Eigen::Vector2d room = s.parts_area.max_xy - s.parts_area.min_xy;
    if (2 * r > room.minCoeff()) {
      throw InputError(path.string() + ": parts_area: part '" + s.parts[i].name +
                       "' does not fit in the area at every yaw");
    }
  }
  return s;
}

}  // namespace kittwin::scene
