#include "vision/debug_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>

#include "vision/pca.h"

namespace kittwin::vision {

cv::Mat DepthPicture(const cv::Mat& depth, const cv::Mat1b& mask) {
  cv::Mat1b valid = depth > 0;
  if (!mask.empty()) valid &= mask;
  double lo = 0, hi = 0;
  cv::minMaxLoc(depth, &lo, &hi, nullptr, nullptr, valid);
  cv::Mat1b grey(depth.size(), uint8_t{0});
  const double span = std::max(1.0, hi - lo);
  for (int v = 0; v < depth.rows; ++v) {
    const uint16_t* d = depth.ptr<uint16_t>(v);
    const uint8_t* m = valid.ptr<uint8_t>(v);
    uint8_t* g = grey.ptr<uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (m[u]) g[u] = static_cast<uint8_t>(255 - std::clamp((d[u] - lo) / span * 200.0, 0.0, 200.0));
    }
  }
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

cv::Scalar Palette(int i) {
  static const cv::Scalar k[] = {{0, 0, 255},   {0, 200, 0},   {255, 0, 0},   {0, 200, 255},
                                 {255, 0, 255}, {255, 255, 0}, {0, 128, 255}, {128, 0, 255},
                                 {0, 255, 128}, {255, 128, 0}};
  return k[((i % 10) + 10) % 10];
}

void DrawDetections(cv::Mat& img, const std::vector<Detection>& dets,
                    const std::vector<Rejection>& rejected) {
  for (const auto& r : rejected) {
    if (r.contour.empty()) continue;
    cv::polylines(img, std::vector<std::vector<cv::Point>>{r.contour}, true, {0, 0, 255}, 1);
    cv::putText(img, r.rule, r.contour[0] + cv::Point(2, -2), cv::FONT_HERSHEY_PLAIN, 0.8,
                {0, 0, 255}, 1);
  }
  for (const auto& d : dets) {
    cv::polylines(img, std::vector<std::vector<cv::Point>>{d.contour}, true, {0, 220, 0}, 1);
    const cv::Point c(cvRound(d.centroid_px.x), cvRound(d.centroid_px.y));
    cv::circle(img, c, 3, {0, 255, 255}, cv::FILLED);
    cv::putText(img, std::to_string(d.id), c + cv::Point(5, -5), cv::FONT_HERSHEY_PLAIN, 1.0,
                {0, 255, 255}, 1);
  }
}

namespace {

const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kMagenta(255, 40, 255);

// A closed outline as a black band with a `col` core; dashed: the core every other 8 px only.
void DrawOutline(cv::Mat& img, const std::vector<cv::Point>& c, const cv::Scalar& col, bool dashed) {
  const std::vector<std::vector<cv::Point>> rings{c};
  cv::polylines(img, rings, true, kBlack, 5, cv::LINE_AA);
  if (!dashed) {
    cv::polylines(img, rings, true, col, 2, cv::LINE_AA);
    return;
  }
  double run = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    const cv::Point2d a = c[i], b = c[(i + 1) % c.size()];
    const double len = cv::norm(b - a);
    for (double t = 0; t < len; t += 1.0, run += 1.0)
      if (std::fmod(run, 16.0) < 8.0) {
        const cv::Point2d p = a + (b - a) * (t / std::max(len, 1e-9));
        const cv::Point2d q = a + (b - a) * (std::min(t + 1.0, len) / std::max(len, 1e-9));
        cv::line(img, p, q, col, 2, cv::LINE_AA);
      }
  }
}

// Text with a black halo, readable on any background.
void DrawLabel(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& col) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, kBlack, 4, cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, col, 1, cv::LINE_AA);
}

const Detection* FindDetection(const std::vector<Detection>& v, int id) {
  for (const auto& d : v)
    if (d.id == id) return &d;
  return nullptr;
}

}  // namespace

cv::Mat DrawMatches(const cv::Mat& obj_img, const std::vector<Detection>& objects,
                    const cv::Mat& hole_img, const std::vector<Detection>& holes,
                    const MatchResult& m, bool same_image,
                    const std::vector<MatchVerdict>& verdicts) {
  cv::Mat canvas;
  cv::Point hole_shift(0, 0);
  if (same_image) {
    canvas = obj_img.clone();
  } else {
    cv::hconcat(obj_img, hole_img, canvas);
    hole_shift = {obj_img.cols, 0};
  }
  bool any_known = false;
  for (size_t k = 0; k < m.matches.size(); ++k) {
    const Detection* o = FindDetection(objects, m.matches[k].object);
    const Detection* h = FindDetection(holes, m.matches[k].hole);
    if (!o || !h) continue;
    const MatchVerdict v = k < verdicts.size() ? verdicts[k] : MatchVerdict::kUnknown;
    any_known = any_known || v != MatchVerdict::kUnknown;
    const cv::Scalar col = v == MatchVerdict::kRight   ? kWhite
                           : v == MatchVerdict::kWrong ? kMagenta
                                                       : Palette(static_cast<int>(k));
    std::vector<cv::Point> hc = h->contour;
    for (auto& p : hc) p += hole_shift;
    DrawOutline(canvas, o->contour, col, v == MatchVerdict::kWrong);
    DrawOutline(canvas, hc, col, v == MatchVerdict::kWrong);
    const cv::Point co(cvRound(o->centroid_px.x), cvRound(o->centroid_px.y));
    const cv::Point ch = cv::Point(cvRound(h->centroid_px.x), cvRound(h->centroid_px.y)) + hole_shift;
    if (same_image) cv::line(canvas, co, ch, col, 1);
    // Labels by snprintf: "o" + std::to_string() trips GCC 12's false -Wrestrict (PR 105329).
    char label[32];
    std::snprintf(label, sizeof(label), "%zu", k + 1);
    DrawLabel(canvas, label, co + cv::Point(-5, 5), col);
    if (v == MatchVerdict::kWrong) std::snprintf(label, sizeof(label), "%zu wrong", k + 1);
    DrawLabel(canvas, label, ch + cv::Point(-5, 5), col);
  }
  if (any_known) {
    DrawLabel(canvas, "white: right match", {8, canvas.rows - 30}, kWhite);
    DrawLabel(canvas, "magenta, dashed: wrong match", {8, canvas.rows - 10}, kMagenta);
  }
  return canvas;
}

void DrawPca(cv::Mat& img, const std::vector<Detection>& dets, const CameraIntrinsics& K,
             const Pose& X_WC) {
  const Pose X_CW = X_WC.inverse();
  auto project = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector3d p = X_CW * p_W;
    return cv::Point(cvRound(K.fx * p.x() / p.z() + K.cx), cvRound(K.fy * p.y() / p.z() + K.cy));
  };
  const Pca pca;
  for (const auto& d : dets) {
    std::vector<Eigen::Vector2d> poly;
    for (const auto& p : d.contour_W) poly.push_back(p.head<2>());
    const Axis a = pca.Compute(poly);
    const Eigen::Vector3d c(a.centre.x(), a.centre.y(), d.plane_z_W);
    cv::polylines(img, std::vector<std::vector<cv::Point>>{d.contour}, true, {200, 200, 200}, 1);
    if (!d.has_axis) {
      cv::putText(img, "no axis", project(c), cv::FONT_HERSHEY_PLAIN, 0.9, {0, 255, 255}, 1);
      continue;
    }
    const Eigen::Vector3d e1(std::cos(d.angle_rad), std::sin(d.angle_rad), 0);
    const Eigen::Vector3d e2(-e1.y(), e1.x(), 0);
    cv::arrowedLine(img, project(c), project(c + e1 * a.major_m), {0, 0, 255}, 2);
    cv::arrowedLine(img, project(c), project(c + e2 * a.minor_m), {255, 0, 0}, 2);
  }
}

cv::Mat DrawIcp(const IcpResult& r) {
  constexpr int kSide = 360;
  cv::Mat canvas(kSide, 2 * kSide, CV_8UC3, cv::Scalar(255, 255, 255));
  double extent = 1e-3;
  for (const auto& p : r.source) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  for (const auto& p : r.target) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  const double s = 0.45 * kSide / extent;
  auto draw = [&](const std::vector<Eigen::Vector2d>& pts, const Eigen::Matrix2d& R,
                  const Eigen::Vector2d& t, int panel, cv::Scalar col) {
    for (const auto& p : pts) {
      const Eigen::Vector2d q = R * p + t;
      cv::circle(canvas, {cvRound(panel * kSide + kSide / 2 + q.x() * s), cvRound(kSide / 2 - q.y() * s)},
                 1, col, cv::FILLED);
    }
  };
  Eigen::Matrix2d R;
  R << std::cos(r.angle_rad), -std::sin(r.angle_rad), std::sin(r.angle_rad), std::cos(r.angle_rad);
  draw(r.target, Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), 0, {0, 160, 0});
  draw(r.source, Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), 0, {0, 0, 220});
  draw(r.target, Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), 1, {0, 160, 0});
  draw(r.source, R, r.translation, 1, {0, 0, 220});
  cv::line(canvas, {kSide, 0}, {kSide, kSide}, {0, 0, 0}, 1);
  char text[160];
  std::snprintf(text, sizeof text, "before");
  cv::putText(canvas, text, {8, 18}, cv::FONT_HERSHEY_PLAIN, 1.1, {0, 0, 0}, 1);
  std::snprintf(text, sizeof text, "after: %.2f deg rms %.2f mm%s", r.angle_rad * 180 / M_PI,
                r.rms_m * 1000, r.symmetric ? " symmetric" : "");
  cv::putText(canvas, text, {kSide + 8, 18}, cv::FONT_HERSHEY_PLAIN, 1.1, {0, 0, 0}, 1);
  return canvas;
}

}  // namespace kittwin::vision
