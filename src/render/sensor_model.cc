// The Carmine sensor model. Order per pixel: surface angle from the exact depth, projector
// shadow, lateral pixel shift, axial Gaussian noise, disparity quantisation, range limits, mm.
// Gaussian draws come from a 4096-entry inverse-CDF table indexed by a SplitMix64 stream seeded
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
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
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

// Standard normal values at the 4096 mid-quantiles (16 KB: stays in L1), rescaled to unit variance
// exactly.
const std::array<float, 4096>& NormalTable() {
  static const std::array<float, 4096> table = [] {
    std::array<double, 4096> v{};
    double ss = 0;
    for (int i = 0; i < 4096; ++i) {
      v[i] = NormalQuantile((i + 0.5) / 4096.0);
      ss += v[i] * v[i];
    }
    const double scale = 1.0 / std::sqrt(ss / 4096.0);
    std::array<float, 4096> t{};
    for (int i = 0; i < 4096; ++i) t[i] = static_cast<float>(v[i] * scale);
    return t;
  }();
  return table;
}

struct FastNormal {
  explicit FastNormal(uint64_t seed) : state(seed) {}
  uint64_t state;
  uint64_t bits = 0;
  int left = 0;
  const std::array<float, 4096>& table = NormalTable();
  float operator()() {
    if (left == 0) {
      uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      bits = z ^ (z >> 31);
      left = 5;
    }
    const float x = table[bits & 0xfff];
    bits >>= 12;
    --left;
    return x;
  }
};

double ClampAngle(double theta, double max_angle) { return std::clamp(theta, 0.0, max_angle); }

bool Continuous(float z0, float z1) { return z1 > 0 && std::abs(z1 - z0) <= 0.01f + 0.03f * z0; }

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

namespace {
void ShadowMaskInto(const RenderedView& view, double baseline_m, std::vector<uint8_t>& mask) {
  const int W = view.K.width, H = view.K.height;
  mask.assign(static_cast<size_t>(W) * H, 0);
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
}

void CosinesInto(const RenderedView& view, std::vector<float>& out) {
  const int W = view.K.width, H = view.K.height;
  out.assign(static_cast<size_t>(W) * H, 0.0f);
  // Back-projection P(u, v) = z (rx[u], ry[v], 1).
  std::vector<float> rx(W), ry(H);
  for (int u = 0; u < W; ++u) rx[u] = static_cast<float>((u - view.K.cx) / view.K.fx);
  for (int v = 0; v < H; ++v) ry[v] = static_cast<float>((v - view.K.cy) / view.K.fy);
  const float* D = view.depth_m.data();
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const float z = D[i];
      if (z <= 0) continue;
      // Tangents from central differences where the neighbours lie on the same surface,
      // one-sided otherwise; no estimate (cos = 1) at isolated pixels.
      const float zl = u > 0 ? D[i - 1] : 0.f, zr = u < W - 1 ? D[i + 1] : 0.f;
      const float zu = v > 0 ? D[i - W] : 0.f, zd = v < H - 1 ? D[i + W] : 0.f;
      const bool l = Continuous(z, zl), r = Continuous(z, zr);
      const bool up = Continuous(z, zu), dn = Continuous(z, zd);
      if (!(l || r) || !(up || dn)) {
        out[i] = 1.0f;
        continue;
      }
      const float px = z * rx[u], py = z * ry[v];
      // tx = P(right) - P(left), ty = P(down) - P(up), each side replaced by P(u, v) if absent.
      const float xr = r ? zr * rx[u + 1] : px, xl = l ? zl * rx[u - 1] : px;
      const float zr_ = r ? zr : z, zl_ = l ? zl : z;
      const float tx0 = xr - xl, tx1 = ry[v] * (zr_ - zl_), tx2 = zr_ - zl_;
      const float yd = dn ? zd * ry[v + 1] : py, yu = up ? zu * ry[v - 1] : py;
      const float zd_ = dn ? zd : z, zu_ = up ? zu : z;
      const float ty0 = rx[u] * (zd_ - zu_), ty1 = yd - yu, ty2 = zd_ - zu_;
      const float n0 = tx1 * ty2 - tx2 * ty1, n1 = tx2 * ty0 - tx0 * ty2,
                  n2 = tx0 * ty1 - tx1 * ty0;
      const float nn = n0 * n0 + n1 * n1 + n2 * n2, pp = px * px + py * py + z * z;
      const float dot = n0 * px + n1 * py + n2 * z;
      out[i] = nn > 0 ? std::min(1.0f, std::abs(dot) / std::sqrt(nn * pp)) : 1.0f;
    }
  }
}
}  // namespace

std::vector<uint8_t> ProjectorShadowMask(const RenderedView& view, double baseline_m) {
  std::vector<uint8_t> mask;
  ShadowMaskInto(view, baseline_m, mask);
  return mask;
}

std::vector<float> SurfaceCosines(const RenderedView& view) {
  std::vector<float> out;
  CosinesInto(view, out);
  return out;
}

SensorModel::SensorModel(SensorSpec spec) : spec_(spec) { CheckSensorSpec(spec_); }

namespace {
// Round half away from zero for the small non-negative values used here (faster than lround).
inline int RoundPos(float x) { return static_cast<int>(x + 0.5f); }
inline int RoundAny(float x) { return static_cast<int>(x + 1024.5f) - 1024; }
}  // namespace

DepthFrame SensorModel::Apply(const RenderedView& view, Rng& rng) const {
  const int W = view.K.width, H = view.K.height;
  const size_t n = static_cast<size_t>(W) * H;
  KITTWIN_DEMAND(view.depth_m.size() == n);
  DepthFrame out;
  out.K = view.K;
  out.rgb = view.rgb;
  out.depth_mm.assign(n, 0);
  const SensorSpec& s = spec_;
  const float lo = static_cast<float>(s.min_range_m), hi = static_cast<float>(s.max_range_m);
  uint16_t* O = out.depth_mm.data();
  if (!s.noise) {
    for (size_t i = 0; i < n; ++i) {
      const double z = view.depth_m[i];
      if (z >= s.min_range_m && z <= s.max_range_m)
        O[i] = static_cast<uint16_t>(std::lround(z * 1000.0));
    }
    return out;
  }

  FastNormal gauss(rng.Next());
  // Per-thread scratch images, reused across frames (Apply stays const and thread-safe).
  thread_local std::vector<uint8_t> shadow;
  thread_local std::vector<float> cosines;
  if (s.shadows) ShadowMaskInto(view, s.baseline_m, shadow);
  const bool need_angle = s.axial || s.lateral;
  if (need_angle) CosinesInto(view, cosines);

  // Angle terms tabulated over cos(theta): lateral sigma (px) and the axial angle term.
  std::array<float, kAngleTable + 1> lat{}, ax{};
  for (int k = 0; k <= kAngleTable; ++k) {
    const double theta =
        ClampAngle(std::acos(static_cast<double>(k) / kAngleTable), s.max_angle_rad);
    lat[k] = static_cast<float>(NguyenLateralSigmaPx(theta));
    const double r = theta / (kHalfPi - theta);
    ax[k] = theta > kPi / 3 ? static_cast<float>(r * r) : 0.0f;
  }
  auto lookup = [](const std::array<float, kAngleTable + 1>& t, float c) {
    const float x = std::clamp(c, 0.0f, 1.0f) * kAngleTable;
    const int k = std::min(static_cast<int>(x), kAngleTable - 1);
    return t[k] + (x - k) * (t[k + 1] - t[k]);
  };

  const float fb = static_cast<float>(s.baseline_m * view.K.fx);
  const float step = static_cast<float>(s.disparity_step_px), inv_step = 1.0f / step;
  const float qk = step / fb;  // quantisation step in depth: z^2 * qk
  const float* D = view.depth_m.data();
  const float* C = need_angle ? cosines.data() : nullptr;
  const uint8_t* S = s.shadows ? shadow.data() : nullptr;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      size_t src = i;
      if (s.lateral) {
        // Lateral noise as a Gaussian pixel shift of the depth sample (Nguyen's sigma_L in px).
        const float sigma = lookup(lat, C[i] > 0 ? C[i] : 1.0f);
        const int su = std::clamp(u + RoundAny(sigma * gauss()), 0, W - 1);
        const int sv = std::clamp(v + RoundAny(sigma * gauss()), 0, H - 1);
        src = static_cast<size_t>(sv) * W + su;
      }
      const float z = D[src];
      if (z <= 0) continue;
      if (S && S[src]) continue;
      float zm = z;
      if (s.axial) {
        const float dz = z - 0.4f;
        float sigma_n = 0.0012f + 0.0019f * dz * dz;
        if (C[src] < 0.5f) sigma_n += 0.0001f / std::sqrt(z) * lookup(ax, C[src]);
        float var = sigma_n * sigma_n;
        if (s.quantization) {
          const float q = z * z * qk;
          var = std::max(0.0f, var - q * q * (1.0f / 12.0f));
        }
        zm += std::sqrt(var) * gauss();
      }
      if (s.quantization && zm > 0) {
        const float d = static_cast<float>(RoundPos(fb / zm * inv_step)) * step;
        zm = d > 0 ? fb / d : 0.0f;
      }
      if (zm >= lo && zm <= hi) O[i] = static_cast<uint16_t>(RoundPos(zm * 1000.0f));
    }
  }
  return out;
}

DepthFrame CaptureCarmine(Renderer& renderer, const SensorModel& model,
                          const std::vector<PosedMesh>& meshes, const Pose& X_WC,
                          const CameraIntrinsics& K, Rng& rng) {
  thread_local RenderedView view;  // reused: no fresh image buffers per frame
  renderer.RenderInto(meshes, X_WC, K, /*with_colour=*/true, &view);
  return model.Apply(view, rng);
}

}  // namespace kittwin::render
