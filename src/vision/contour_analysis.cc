#include "vision/contour_analysis.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "vision/camera_geometry.h"

namespace kittwin::vision {

const char* ToString(ViewKind view) { return view == ViewKind::kObjects ? "objects" : "holes"; }

ContourAnalysis::Params ContourAnalysis::Params::Read(const ParamSet& s) {
  Params p;
  p.border_px = s.Int("border_px", p.border_px, 0, 100);
  p.min_samples = s.Int("min_samples", p.min_samples, 1, 100000);
  p.min_kept_fraction = s.Double("min_kept_fraction", p.min_kept_fraction, 0.0, 1.0);
  p.max_occluded_fraction =
      s.Double("max_occluded_fraction", p.max_occluded_fraction, 0.0, 1.0);
  p.min_step_m = s.Double("min_step_m", p.min_step_m, 0.001, 1.0);
  p.min_area_m2 = s.Double("min_area_m2", p.min_area_m2, 0.0, 10.0);
  p.max_area_m2 = s.Double("max_area_m2", p.max_area_m2, 0.0, 10.0);
  p.min_width_m = s.Double("min_width_m", p.min_width_m, 0.0, 10.0);
  p.half_pixel_correction = s.Bool("half_pixel_correction", p.half_pixel_correction);
  return p;
}

namespace {
// Pixels of a traced outline on the plane z = plane_z (pixels whose ray misses it are left out).
std::vector<Eigen::Vector3d> OnPlane(const std::vector<cv::Point>& outline,
                                     const CameraIntrinsics& K, const Pose& X_WC, double plane_z) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(outline.size());
  for (const auto& p : outline) {
    if (auto w = IntersectHorizontalPlane(K, X_WC, p.x, p.y, plane_z)) out.push_back(*w);
  }
  return out;
}
}  // namespace

double PolygonArea(const std::vector<Eigen::Vector3d>& c) {
  double a = 0;
  for (size_t i = 0, n = c.size(); i < n; ++i) {
    const auto& p = c[i];
    const auto& q = c[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return std::abs(a) / 2;
}

std::array<double, 7> HuMoments(const std::vector<Eigen::Vector3d>& c) {
  std::vector<cv::Point2f> mm;
  mm.reserve(c.size());
  if (c.empty()) return {};
  const Eigen::Vector3d o = c[0];
  for (const auto& p : c) {
    mm.emplace_back(static_cast<float>((p.x() - o.x()) * 1000), static_cast<float>((p.y() - o.y()) * 1000));
  }
  std::array<double, 7> hu{};
  cv::HuMoments(cv::moments(mm), hu.data());
  return hu;
}

Detection ContourAnalysis::Describe(const std::vector<cv::Point>& outline,
                                    const CameraIntrinsics& K, const Pose& X_WC, ViewKind view,
                                    double plane_z) const {
  Detection d;
  d.view = view;
  d.contour = outline;
  d.plane_z_W = plane_z;
  d.contour_W = OnPlane(outline, K, X_WC, plane_z);
  const cv::Moments m = cv::moments(outline);
  if (std::abs(m.m00) > 0) {
    d.centroid_px = {m.m10 / m.m00, m.m01 / m.m00};
  } else if (!outline.empty()) {
    d.centroid_px = outline[0];
  }
  if (auto w = IntersectHorizontalPlane(K, X_WC, d.centroid_px.x, d.centroid_px.y, plane_z)) {
    d.centroid_W = *w;
  }
  d.area_m2 = PolygonArea(d.contour_W);
  for (size_t i = 0, n = d.contour_W.size(); i < n; ++i) {
    d.perimeter_m += (d.contour_W[(i + 1) % n] - d.contour_W[i]).head<2>().norm();
  }
  if (p_.half_pixel_correction) {
    // The traced outline runs through the centres of the boundary pixels, half a pixel inside
    // the true edge: add the strip of half a pixel's footprint along the perimeter.
    const double range = (d.centroid_W - X_WC.translation()).norm();
    const double pixel_m = range / std::sqrt(K.fx * K.fy);
    d.area_m2 += 0.5 * pixel_m * d.perimeter_m;
  }
  d.hu = HuMoments(d.contour_W);
  std::vector<Eigen::Vector2d> poly;
  poly.reserve(d.contour_W.size());
  for (const auto& p : d.contour_W) poly.push_back(p.head<2>());
  const Axis axis = pca_.Compute(poly);
  d.has_axis = axis.has_axis;
  d.angle_rad = axis.angle_rad;
  d.axis_ratio = axis.ratio;
  return d;
}

ContourAnalysis::Result ContourAnalysis::Analyse(const std::vector<Candidate>& cands,
                                                 const CameraIntrinsics& K, const Pose& X_WC,
                                                 ViewKind view, int first_id) const {
  Result r;
  auto reject = [&](const Candidate& c, const char* rule, const std::string& detail) {
    r.rejected.push_back({view, c.outline.empty() ? c.region : c.outline, rule, detail});
  };
  auto at_border = [&](const std::vector<cv::Point>& pts) {
    for (const auto& p : pts) {
      if (p.x < p_.border_px || p.y < p_.border_px || p.x >= K.width - p_.border_px ||
          p.y >= K.height - p_.border_px) {
        return true;
      }
    }
    return false;
  };
  const double sign = view == ViewKind::kObjects ? 1.0 : -1.0;
  std::vector<Detection> accepted;
  for (const auto& c : cands) {
    std::ostringstream ss;
    if (c.touches_border || at_border(c.region) || at_border(c.outline)) {
      reject(c, "border", "reaches the image border");
      continue;
    }
    if (c.n_in < p_.min_samples || c.n_out < p_.min_samples) {
      ss << "samples in/out " << c.n_in << "/" << c.n_out;
      reject(c, "no_data", ss.str());
      continue;
    }
    if (c.kept_in < p_.min_kept_fraction || c.kept_out < p_.min_kept_fraction) {
      ss << "kept in/out " << c.kept_in << "/" << c.kept_out;
      reject(c, "filtered", ss.str());
      continue;
    }
    if (sign * c.step() < p_.min_step_m) {
      ss << "step " << c.step() * 1000 << " mm";
      reject(c, "wrong_step", ss.str());
      continue;
    }
    if (c.occluded > p_.max_occluded_fraction) {
      ss << "outer band " << c.occluded * 100 << "% under an occluder";
      reject(c, "occluded", ss.str());
      continue;
    }
    if (!c.refined || c.outline.size() < 3) {
      reject(c, "not_closed", "no outline traced");
      continue;
    }
    const double plane = view == ViewKind::kObjects ? c.h_in : c.h_out;
    Detection d = Describe(c.outline, K, X_WC, view, plane);
    d.step_m = c.step();
    for (const auto& in : c.inner) {
      std::vector<Eigen::Vector3d> w = OnPlane(in, K, X_WC, plane);
      if (w.size() >= 3) d.inner_W.push_back(std::move(w));
    }
    if (d.area_m2 < p_.min_area_m2) {
      ss << "area " << d.area_m2 * 1e6 << " mm^2";
      reject(c, "too_small", ss.str());
      continue;
    }
    if (d.area_m2 > p_.max_area_m2) {
      ss << "area " << d.area_m2 * 1e6 << " mm^2";
      reject(c, "too_large", ss.str());
      continue;
    }
    std::vector<Eigen::Vector2d> poly;
    for (const auto& p : d.contour_W) poly.push_back(p.head<2>());
    const Axis axis = pca_.Compute(poly);
    if (axis.minor_m * 2 < p_.min_width_m) {
      ss << "width " << axis.minor_m * 2000 << " mm";
      reject(c, "thin", ss.str());
      continue;
    }
    accepted.push_back(std::move(d));
  }
  // Duplicates: two enclosed regions of one feature (noise edges across a top face) refine to
  // the same outline; keep the larger.
  std::vector<size_t> order(accepted.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return accepted[a].area_m2 > accepted[b].area_m2; });
  std::vector<bool> keep(accepted.size(), true);
  for (size_t oi = 0; oi < order.size(); ++oi) {
    const auto& big = accepted[order[oi]];
    if (!keep[order[oi]]) continue;
    for (size_t oj = oi + 1; oj < order.size(); ++oj) {
      auto& small = accepted[order[oj]];
      if (!keep[order[oj]]) continue;
      if (cv::pointPolygonTest(big.contour, small.centroid_px, false) >= 0) {
        keep[order[oj]] = false;
        r.rejected.push_back({view, small.contour, "duplicate", "inside a larger outline"});
      }
    }
  }
  int id = first_id;
  for (size_t i = 0; i < accepted.size(); ++i) {
    if (!keep[i]) continue;
    accepted[i].id = id++;
    r.detections.push_back(std::move(accepted[i]));
  }
  return r;
}

}  // namespace kittwin::vision
