// The Carmine sensor model. Order per pixel: surface angle from the exact depth, projector
// shadow, lateral pixel shift, axial Gaussian noise, disparity quantisation, range limits, mm.
// Gaussian draws come from a 65536-entry inverse-CDF table indexed by a SplitMix64 stream seeded
// with one draw of the caller's Rng: ~1 ns per draw (Rng::Normal costs ~30 ns: 30 ms a frame).
#include "render/sensor_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"

namespace kittwin::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = kPi / 2;
constexpr int kAngleTable = 1024;

// Acklam's rational approximation of the standard normal quantile (relative error < 1.2e-9).
double NormalQuantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double pl = 0.02425;
  if (p < pl) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - pl) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

// Standard normal values at the 65536 mid-quantiles, rescaled to unit variance exactly.
const std::array<float, 65536>& NormalTable() {
  static const std::array<float, 65536> table = [] {
    std::array<double, 65536> v{};
    double ss = 0;
    for (int i = 0; i < 65536; ++i) {
      v[i] = NormalQuantile((i + 0.5) / 65536.0);
      ss += v[i] * v[i];
    }
    const double scale = 1.0 / std::sqrt(ss / 65536.0);
    std::array<float, 65536> t{};
    for (int i = 0; i < 65536; ++i) t[i] = static_cast<float>(v[i] * scale);
    return t;
  }();
  return table;
}

struct FastNormal {
  explicit FastNormal(uint64_t seed) : state(seed) {}
  uint64_t state;
  uint64_t bits = 0;
  int left = 0;
  const std::array<float, 65536>& table = NormalTable();
  float operator()() {
    if (left == 0) {
      uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      bits = z ^ (z >> 31);
      left = 4;
    }
    const float x = table[bits & 0xffff];
    bits >>= 16;
    --left;
    return x;
  }
};

double ClampAngle(double theta, double max_angle) { return std::clamp(theta, 0.0, max_angle); }

bool Continuous(float z0, float z1) {
  return z1 > 0 && std::abs(z1 - z0) <= 0.01f + 0.03f * z0;
}

}  // namespace

void CheckSensorSpec(const SensorSpec& s) {
  auto bad = [](const std::string& field, double value, const std::string& why) {
    throw InputError("sensor model: " + field + " = " + std::to_string(value) + ": " + why);
  };
  if (!(std::isfinite(s.min_range_m) && s.min_range_m >= 0))
    bad("min_range_m", s.min_range_m, "must be >= 0");
  if (!(std::isfinite(s.max_range_m) && s.max_range_m > s.min_range_m && s.max_range_m < 65.0))
    bad("max_range_m", s.max_range_m, "must be above min_range_m and below 65 m (uint16 mm)");
  if (!(std::isfinite(s.baseline_m) && s.baseline_m > 0 && s.baseline_m < 1))
    bad("baseline_m", s.baseline_m, "must be in (0, 1) m");
  if (!(std::isfinite(s.disparity_step_px) && s.disparity_step_px > 0 && s.disparity_step_px <= 1))
    bad("disparity_step_px", s.disparity_step_px, "must be in (0, 1] px");
  if (!(s.max_angle_rad > 0 && s.max_angle_rad < kHalfPi - 1e-3))
    bad("max_angle_rad", s.max_angle_rad, "must be in (0, pi/2)");
}

double NguyenAxialSigma(double z, double theta) {
  double s = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
  if (theta > kPi / 3) {
    const double r = theta / (kHalfPi - theta);
    s += 0.0001 / std::sqrt(z) * r * r;
  }
  return s;
}

double NguyenLateralSigmaPx(double theta) { return 0.8 + 0.035 * theta / (kHalfPi - theta); }

double QuantizationStep(double z, double fx, const SensorSpec& spec) {
  return z * z * spec.disparity_step_px / (spec.baseline_m * fx);
}

double ExpectedDepthSigma(double z, double theta, double fx, const SensorSpec& spec) {
  if (!spec.noise) return 0.0;
  theta = ClampAngle(theta, spec.max_angle_rad);
  const double q = QuantizationStep(z, fx, spec);
  if (spec.axial) return NguyenAxialSigma(z, theta);
  if (spec.quantization) return q / std::sqrt(12.0);
  return 0.0;
}

std::vector<uint8_t> ProjectorShadowMask(const RenderedView& view, double baseline_m) {
  const int W = view.K.width, H = view.K.height;
  std::vector<uint8_t> mask(static_cast<size_t>(W) * H, 0);
  const double fb = view.K.fx * baseline_m;
  for (int v = 0; v < H; ++v) {
    const float* row = &view.depth_m[static_cast<size_t>(v) * W];
    uint8_t* m = &mask[static_cast<size_t>(v) * W];
    double min_up = std::numeric_limits<double>::infinity();
    for (int u = W - 1; u >= 0; --u) {
      const float z = row[u];
      if (z <= 0) continue;
      const double up = u - fb / z;  // the projector column of this surface point
      if (up >= min_up - 1e-3) {
        m[u] = 1;
      } else {
        min_up = up;
      }
    }
  }
  return mask;
}

std::vector<float> SurfaceCosines(const RenderedView& view) {
  const int W = view.K.width, H = view.K.height;
  const double fx = view.K.fx, fy = view.K.fy, cx = view.K.cx, cy = view.K.cy;
  std::vector<float> out(static_cast<size_t>(W) * H, 0.0f);
  auto P = [&](int u, int v, float z) {
    return Eigen::Vector3d(z * (u - cx) / fx, z * (v - cy) / fy, z);
  };
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const float z = view.depth_m[i];
      if (z <= 0) continue;
      // Tangents from central differences where the neighbours are on the same surface,
      // one-sided otherwise.
      const float zl = u > 0 ? view.depth_m[i - 1] : 0.f, zr = u < W - 1 ? view.depth_m[i + 1] : 0.f;
      const float zu = v > 0 ? view.depth_m[i - W] : 0.f, zd = v < H - 1 ? view.depth_m[i + W] : 0.f;
      const bool l = Continuous(z, zl), r = Continuous(z, zr), up = Continuous(z, zu),
                 dn = Continuous(z, zd);
      if (!(l || r) || !(up || dn)) {
        out[i] = 1.0f;
        continue;
      }
      const Eigen::Vector3d p = P(u, v, z);
      const Eigen::Vector3d tx = (r ? P(u + 1, v, zr) : p) - (l ? P(u - 1, v, zl) : p);
      const Eigen::Vector3d ty = (dn ? P(u, v + 1, zd) : p) - (up ? P(u, v - 1, zu) : p);
      const Eigen::Vector3d n = tx.cross(ty);
      const double nn = n.norm();
      out[i] = nn > 0 ? static_cast<float>(std::abs(n.dot(p)) / (nn * p.norm())) : 1.0f;
    }
  }
  return out;
}

SensorModel::SensorModel(SensorSpec spec) : spec_(spec) { CheckSensorSpec(spec_); }

DepthFrame SensorModel::Apply(const RenderedView& view, Rng& rng) const {
  const int W = view.K.width, H = view.K.height;
  const size_t n = static_cast<size_t>(W) * H;
  KITTWIN_DEMAND(view.depth_m.size() == n);
  DepthFrame out;
  out.K = view.K;
  out.rgb = view.rgb;
  out.depth_mm.assign(n, 0);
  const SensorSpec& s = spec_;
  const double lo = s.min_range_m, hi = s.max_range_m;
  auto to_mm = [&](double z) -> uint16_t {
    if (!(z >= lo && z <= hi)) return 0;
    return static_cast<uint16_t>(std::lround(z * 1000.0));
  };
  if (!s.noise) {
    for (size_t i = 0; i < n; ++i) out.depth_mm[i] = to_mm(view.depth_m[i]);
    return out;
  }

  FastNormal gauss(rng.Next());
  const std::vector<uint8_t> shadow =
      s.shadows ? ProjectorShadowMask(view, s.baseline_m) : std::vector<uint8_t>();
  const bool need_angle = s.axial || s.lateral;
  const std::vector<float> cosines = need_angle ? SurfaceCosines(view) : std::vector<float>();

  // Angle terms tabulated over cos(theta): lateral sigma (px) and the axial angle term.
  std::array<float, kAngleTable + 1> lat{}, ax{};
  for (int k = 0; k <= kAngleTable; ++k) {
    const double theta = ClampAngle(std::acos(static_cast<double>(k) / kAngleTable), s.max_angle_rad);
    lat[k] = static_cast<float>(NguyenLateralSigmaPx(theta));
    const double r = theta / (kHalfPi - theta);
    ax[k] = theta > kPi / 3 ? static_cast<float>(r * r) : 0.0f;
  }
  auto lookup = [&](const std::array<float, kAngleTable + 1>& t, float c) {
    const float x = std::clamp(c, 0.0f, 1.0f) * kAngleTable;
    const int k = std::min(static_cast<int>(x), kAngleTable - 1);
    const float f = x - k;
    return t[k] + f * (t[k + 1] - t[k]);
  };

  const double fb = s.baseline_m * view.K.fx;
  const double step = s.disparity_step_px;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      size_t src = i;
      if (s.lateral) {
        const float c = cosines[i] > 0 ? cosines[i] : 1.0f;
        const float sigma = lookup(lat, c);
        const int su = std::clamp(u + static_cast<int>(std::lround(sigma * gauss())), 0, W - 1);
        const int sv = std::clamp(v + static_cast<int>(std::lround(sigma * gauss())), 0, H - 1);
        src = static_cast<size_t>(sv) * W + su;
      }
      const double z = view.depth_m[src];
      if (z <= 0) continue;
      if (s.shadows && shadow[src]) continue;
      double zm = z;
      if (s.axial) {
        const double base = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
        const double sigma_n = base + 0.0001 / std::sqrt(z) * lookup(ax, cosines[src]);
        double var = sigma_n * sigma_n;
        if (s.quantization) {
          const double q = z * z * step / fb;
          var = std::max(0.0, var - q * q / 12.0);
        }
        zm += std::sqrt(var) * gauss();
      }
      if (s.quantization && zm > 0) {
        const double d = std::round(fb / zm / step) * step;
        zm = d > 0 ? fb / d : 0.0;
      }
      out.depth_mm[i] = to_mm(zm);
    }
  }
  return out;
}

DepthFrame CaptureCarmine(Renderer& renderer, const SensorModel& model,
                          const std::vector<PosedMesh>& meshes, const Pose& X_WC,
                          const CameraIntrinsics& K, Rng& rng) {
  const RenderedView view = renderer.Render(meshes, X_WC, K, /*with_colour=*/true);
  return model.Apply(view, rng);
}

}  // namespace kittwin::render
