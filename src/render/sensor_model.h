// The Primesense Carmine 1.09 (PS1080 structured light) applied to exact rendered depth: range
// limits, projector shadows, lateral pixel shift, axial noise (Nguyen et al. 2012) and 1/8 px
// disparity quantisation (z = b f / d). Output as the device gives it: uint16 mm, 0 = no data,
// plus the rendered colour. Random draws only from the caller's Rng. Bad specs throw InputError.
#pragma once

#include <cstdint>
#include <vector>

#include "common/depth_frame.h"
#include "common/rng.h"
#include "render/renderer.h"

namespace kittwin::render {

struct SensorSpec {
  double min_range_m = 0.35;  // nearer -> 0 (no data)
  double max_range_m = 1.4;   // farther -> 0
  double baseline_m = 0.075;  // projector beside the camera along +x of the camera frame
  double disparity_step_px = 0.125;
  /// Master switch: false gives exact depth (rounded to mm; range limits still apply).
  bool noise = true;
  bool quantization = true;  // disparity rounded to disparity_step_px
  bool axial = true;         // Nguyen axial sigma_z(z, theta)
  bool lateral = true;       // Nguyen lateral sigma_L(theta) as a Gaussian pixel shift
  bool shadows = true;       // no data where the projector cannot see the surface
  /// Surface angles beyond this are clamped in the noise formulas (they diverge at 90 deg).
  double max_angle_rad = 85.0 * 3.14159265358979323846 / 180.0;
};

/// Checks a spec; throws InputError naming the bad field and value.
void CheckSensorSpec(const SensorSpec& spec);

/// Nguyen et al. 2012 axial sigma (m) at depth z (m) and surface angle theta (rad, between the
/// surface normal and the viewing ray): 0.0012 + 0.0019 (z - 0.4)^2, plus
/// 0.0001/sqrt(z) theta^2 / (pi/2 - theta)^2 above 60 deg.
double NguyenAxialSigma(double z_m, double theta_rad);
/// Nguyen et al. 2012 lateral sigma in pixels: 0.8 + 0.035 theta / (pi/2 - theta)
/// (in metres: times z / fx).
double NguyenLateralSigmaPx(double theta_rad);
/// Depth step (m) of one disparity quantum at depth z: z^2 step / (b fx).
double QuantizationStep(double z_m, double fx, const SensorSpec& spec);

/// The standard deviation (m) of the model's depth error on a surface at z, theta for the terms
/// that are switched on (axial and quantisation; lateral and shadows excluded). With both on
/// it is Nguyen's sigma: the Gaussian part is drawn with variance sigma_N^2 - q^2/12, since
/// Nguyen's measurements already include the PS1080's quantisation.
double ExpectedDepthSigma(double z_m, double theta_rad, double fx, const SensorSpec& spec);

/// 1 where the projector (baseline b along +x) cannot see the surface the camera sees, for each
/// pixel of an exact depth image (0 = no surface). The camera and projector form a rectified
/// pair, so a point is shadowed iff a camera-visible point to its right in the same row has a
/// projector column u - fx b / z at or left of its own (exact for occluders the camera sees).
std::vector<uint8_t> ProjectorShadowMask(const RenderedView& view, double baseline_m);

/// cos(theta) per pixel: the angle between the surface normal (from depth differences) and the
/// viewing ray; 1 where it cannot be estimated, 0 where there is no depth.
std::vector<float> SurfaceCosines(const RenderedView& view);

class SensorModel {
 public:
  explicit SensorModel(SensorSpec spec = {});
  const SensorSpec& spec() const { return spec_; }

  /// Depth frame (uint16 mm, 0 = no data) and colour as the Carmine would give them for the
  /// exact view. Draws from `rng` (one value per call seeds a fast local generator).
  DepthFrame Apply(const RenderedView& view, Rng& rng) const;

 private:
  SensorSpec spec_;
};

/// Render + sensor model in one call: what src/sim and `kittwin render` use.
DepthFrame CaptureCarmine(Renderer& renderer, const SensorModel& model,
                          const std::vector<PosedMesh>& meshes, const Pose& X_WC,
                          const CameraIntrinsics& K, Rng& rng);

}  // namespace kittwin::render
