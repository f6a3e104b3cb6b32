#include "bench/calibration_file.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "common/error.h"
#include "common/units.h"
#include "scene/yaml_reader.h"

namespace kittwin::bench {
namespace {


std::string Triple(const Eigen::Vector3d& v, double scale, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << "[" << v.x() * scale << ", " << v.y() * scale
    << ", " << v.z() * scale << "]";
  return s.str();
}

}  // namespace

std::string CalibrationYaml(const CameraCalibration& c) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(4);
  s << "# kittwin calibrate: the camera's intrinsics and its mount X_FC (camera in the flange)\n"
    << "scene: " << c.scene_name << "\n"
    << "image:\n  width_px: " << c.K.width << "\n  height_px: " << c.K.height << "\n"
    << "intrinsics:\n  fx_px: " << c.K.fx << "\n  fy_px: " << c.K.fy << "\n  cx_px: " << c.K.cx
    << "\n  cy_px: " << c.K.cy << "\n"
    << "mount:\n  xyz_m: " << Triple(c.X_FC.translation(), 1.0, 6)
    << "\n  rpy_deg: " << Triple(RpyFromRotation(c.X_FC.linear()), 1 / kDeg, 4) << "\n"
    << "residuals:\n  reprojection_rms_px: " << c.reprojection_rms_px
    << "\n  hand_eye_rms_mm: " << c.hand_eye_rms_mm
    << "\n  hand_eye_rms_deg: " << c.hand_eye_rms_deg << "\n"
    << "views_planned: " << c.views_planned << "\n"
    << "poses:  # flange in the robot base at each view used, as the arm reported it\n";
  for (const Pose& X : c.X_BF_used)
    s << "  - {xyz_m: " << Triple(X.translation(), 1.0, 6)
      << ", rpy_deg: " << Triple(RpyFromRotation(X.linear()), 1 / kDeg, 4) << "}\n";
  return s.str();
}

CameraCalibration ReadCalibration(const std::filesystem::path& path, const scene::Scene& scene,
                                  const std::string& key) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(key + ": value '" + path.string() + "': no such calibration file");
  const scene::YamlReader root = scene::YamlReader::Open(path);
  CameraCalibration c;
  c.scene_name = root.String("scene");
  const scene::CameraSpec& cam = scene.camera;
  {
    const scene::YamlReader im = root.Map("image");
    c.K.width = im.Int("width_px", 16, 8192);
    c.K.height = im.Int("height_px", 16, 8192);
    if (c.K.width != cam.K.width)
      im.Fail("width_px", "differs from the scene's camera (" + std::to_string(cam.K.width) + ")");
    if (c.K.height != cam.K.height)
      im.Fail("height_px", "differs from the scene's camera (" + std::to_string(cam.K.height) + ")");
    im.RejectUnknown();
  }
  {
    const scene::YamlReader in = root.Map("intrinsics");
    c.K.fx = in.Double("fx_px", 0.8 * cam.K.fx, 1.2 * cam.K.fx);
    c.K.fy = in.Double("fy_px", 0.8 * cam.K.fy, 1.2 * cam.K.fy);
    c.K.cx = in.Double("cx_px", 0.0, c.K.width);
    c.K.cy = in.Double("cy_px", 0.0, c.K.height);
    in.RejectUnknown();
  }
  {
    const scene::YamlReader m = root.Map("mount");
    c.X_FC = m.XyzRpy("xyz_m", "rpy_deg", 1.0);
    if ((c.X_FC.translation() - cam.X_FC.translation()).norm() > 0.05)
      m.Fail("xyz_m", "is more than 50 mm from the scene's camera.mount_xyz_m");
    if (AngleBetween(c.X_FC.linear(), cam.X_FC.linear()) > 10 * kDeg)
      m.Fail("rpy_deg", "is more than 10 deg from the scene's camera.mount_rpy_deg");
    m.RejectUnknown();
  }
  {
    const scene::YamlReader r = root.Map("residuals");
    c.reprojection_rms_px = r.Double("reprojection_rms_px", 0.0, 1e3);
    c.hand_eye_rms_mm = r.Double("hand_eye_rms_mm", 0.0, 1e4);
    c.hand_eye_rms_deg = r.Double("hand_eye_rms_deg", 0.0, 360.0);
    r.RejectUnknown();
  }
  c.views_planned = root.Int("views_planned", 0, 100000);
  const scene::YamlReader poses = root.Sequence("poses");
  for (size_t i = 0; i < poses.size(); ++i) {
    const scene::YamlReader p = poses.Element(i);
    if (!p.node().IsMap()) p.FailHere("is not a map of xyz_m and rpy_deg");
    c.X_BF_used.push_back(p.XyzRpy("xyz_m", "rpy_deg", 5.0));
    p.RejectUnknown();
  }
  root.RejectUnknown();
  return c;
}

}  // namespace kittwin::bench
