#include "vision/contour_finder.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "vision/camera_geometry.h"

namespace kittwin::vision {
namespace {

// cv::findContours on the bounding box of the image's non-zero pixels only, with the box's corner
// as the offset: findContours pads its input with a zero border and traces only non-zero pixels,
// so the contours, their order and the hierarchy are those of the whole image, but the copy it
// makes of its input (and the scan) cover the box, not the frame.
void FindContoursInBox(const cv::Mat1b& image, std::vector<std::vector<cv::Point>>& contours,
                       std::vector<cv::Vec4i>& hierarchy, int mode) {
  const cv::Rect box = cv::boundingRect(image);
  contours.clear();
  hierarchy.clear();
  if (box.empty()) return;
  cv::findContours(image(box), contours, hierarchy, mode, cv::CHAIN_APPROX_NONE, box.tl());
}

double Median(std::vector<double>& v) {
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  return v[mid];
}

}  // namespace

void ContourFinder::RefinedOutline(const cv::Mat1b& feature, cv::Point offset,
                                   Candidate& cand) const {
  // RETR_CCOMP: level 1 = the feature's outer borders (the same traces RETR_EXTERNAL gives),
  // level 2 = the holes in them.
  std::vector<std::vector<cv::Point>> fc;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(feature, fc, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE, offset);
  double best = 0;
  int best_i = -1;
  for (size_t j = 0; j < fc.size(); ++j) {
    if (hierarchy[j][3] >= 0) continue;
    const double a = std::abs(cv::contourArea(fc[j]));
    if (a > best) {
      best = a;
      best_i = static_cast<int>(j);
    }
  }
  if (best_i < 0) return;
  for (int h = hierarchy[best_i][2]; h >= 0; h = hierarchy[h][0]) {
    if (std::abs(cv::contourArea(fc[h])) >= p_.min_region_px) cand.inner.push_back(std::move(fc[h]));
  }
  cand.outline = std::move(fc[best_i]);
  cand.refined = true;
}

ContourFinder::Params ContourFinder::Params::Read(const ParamSet& s) {
  Params p;
  p.band_px = s.Int("band_px", p.band_px, 1, 20);
  p.gap_px = s.Int("gap_px", p.gap_px, 0, 20);
  p.refine_reach_px = s.Int("refine_reach_px", p.refine_reach_px, 1, 50);
  p.refine_margin_m = s.Double("refine_margin_m", p.refine_margin_m, 0.0005, 0.1);
  p.min_step_m = s.Double("min_step_m", p.min_step_m, 0.001, 1.0);
  p.min_region_px = s.Int("min_region_px", p.min_region_px, 1, 1000000);
  p.occluder_margin_m = s.Double("occluder_margin_m", p.occluder_margin_m, 0.0, 10.0);
  return p;
}

std::vector<std::vector<cv::Point>> ContourFinder::OpenEdges(const cv::Mat1b& edges,
                                                             int min_length_px) {
  std::vector<std::vector<cv::Point>> contours, open;
  std::vector<cv::Vec4i> hierarchy;
  FindContoursInBox(edges, contours, hierarchy, cv::RETR_CCOMP);
  for (size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] < 0 && hierarchy[i][2] < 0 &&
        static_cast<int>(contours[i].size()) >= min_length_px) {
      open.push_back(contours[i]);
    }
  }
  return open;
}

std::vector<Candidate> ContourFinder::Find(const cv::Mat1b& edges, const cv::Mat1w& depth,
                                           const cv::Mat1b& keep, const CameraIntrinsics& K,
                                           const Pose& X_WC, ViewKind view) const {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  // RETR_CCOMP: level 1 = outer borders of edge components, level 2 = the holes in them, i.e.
  // the regions the edges enclose (a part's top face, a pocket, the box plate).
  FindContoursInBox(edges, contours, hierarchy, cv::RETR_CCOMP);
  const HeightModel hm(K, X_WC);
  const cv::Rect image(0, 0, edges.cols, edges.rows);
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  // Per-candidate images are views into frame-sized per-thread buffers (no allocation per
  // region); every filter treats its view as the whole image (BORDER_ISOLATED).
  thread_local struct {
    cv::Mat1b inside, eroded, grown_gap, grown_out, grown_reach, band_in, band_out, feature, closed,
        unknown;
  } w;
  for (cv::Mat1b* m : {&w.inside, &w.eroded, &w.grown_gap, &w.grown_out, &w.grown_reach, &w.band_in,
                       &w.band_out, &w.feature, &w.closed, &w.unknown}) {
    m->create(edges.size());
  }
  const int iso = cv::BORDER_CONSTANT | cv::BORDER_ISOLATED;
  const cv::Scalar morph_border = cv::morphologyDefaultBorderValue();
  std::vector<Candidate> out;
  for (size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] < 0) continue;  // outer border of an edge component
    const auto& c = contours[i];
    if (std::abs(cv::contourArea(c)) < p_.min_region_px) continue;
    Candidate cand;
    cand.region = c;
    const cv::Rect box = cv::boundingRect(c);
    if (box.x <= 1 || box.y <= 1 || box.br().x >= edges.cols - 1 || box.br().y >= edges.rows - 1) {
      cand.touches_border = true;  // cut by the image border: not measured (rule "border")
      out.push_back(std::move(cand));
      continue;
    }
    const int pad = std::max(p_.gap_px + p_.band_px, p_.refine_reach_px) + 2;
    cv::Rect roi = box;
    roi = cv::Rect(roi.x - pad, roi.y - pad, roi.width + 2 * pad, roi.height + 2 * pad) & image;
    cv::Mat1b inside = w.inside(roi), eroded = w.eroded(roi), grown_gap = w.grown_gap(roi),
              grown_out = w.grown_out(roi), grown_reach = w.grown_reach(roi),
              band_in = w.band_in(roi), band_out = w.band_out(roi);
    inside.setTo(0);
    cv::drawContours(inside, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED, cv::LINE_8,
                     cv::noArray(), 0, -roi.tl());
    cv::erode(inside, eroded, k3, {-1, -1}, p_.band_px, iso, 0);
    cv::dilate(inside, grown_gap, k3, {-1, -1}, p_.gap_px, iso, morph_border);
    cv::dilate(grown_gap, grown_out, k3, {-1, -1}, p_.band_px, iso, morph_border);
    cv::bitwise_not(eroded, band_in);
    cv::bitwise_and(inside, band_in, band_in);
    cv::bitwise_not(grown_gap, band_out);
    cv::bitwise_and(grown_out, band_out, band_out);
    std::vector<double> hin, hout;
    std::vector<float> hout_dropped;  // outer band: heights of pixels the range filter dropped
    int total_in = 0, total_out = 0, kept_in = 0, kept_out = 0;
    // World height of a pixel with data (as float, the precision bands and thresholds use);
    // computed only where a band or the refinement reads it.
    auto height_at = [&](int u, int v, uint16_t z) {
      return static_cast<float>(hm.Height(u, v, z * 0.001));
    };
    for (int y = 0; y < roi.height; ++y) {
      const uint16_t* d = depth.ptr<uint16_t>(roi.y + y);
      const uint8_t* kp = keep.ptr<uint8_t>(roi.y + y);
      const uint8_t* bi = band_in.ptr<uint8_t>(y);
      const uint8_t* bo = band_out.ptr<uint8_t>(y);
      for (int x = 0; x < roi.width; ++x) {
        if (!bi[x] && !bo[x]) continue;
        const int u = roi.x + x, v = roi.y + y;
        const uint16_t z = d[u];
        const bool k = kp[u] != 0;
        if (bi[x]) {
          ++total_in;
          if (k) ++kept_in;
          if (k && z) hin.push_back(height_at(u, v, z));
        } else {
          ++total_out;
          if (k) ++kept_out;
          if (k && z) hout.push_back(height_at(u, v, z));
          if (!k && z) hout_dropped.push_back(height_at(u, v, z));
        }
      }
    }
    cand.n_in = static_cast<int>(hin.size());
    cand.n_out = static_cast<int>(hout.size());
    cand.kept_in = total_in ? static_cast<double>(kept_in) / total_in : 0;
    cand.kept_out = total_out ? static_cast<double>(kept_out) / total_out : 0;
    cand.h_in = Median(hin);
    cand.h_out = Median(hout);
    if (total_out > 0 && !hout_dropped.empty()) {
      const double above = std::max(cand.h_in, cand.h_out) + p_.occluder_margin_m;
      const auto n = std::count_if(hout_dropped.begin(), hout_dropped.end(),
                                   [&](float h) { return h > above; });
      cand.occluded = static_cast<double>(n) / total_out;
    }
    const double step = cand.step();
    const bool right_kind =
        view == ViewKind::kObjects ? step >= p_.min_step_m : step <= -p_.min_step_m;
    if (right_kind && cand.n_in > 0 && cand.n_out > 0) {
      // Refine: threshold near the top of the part (objects) or of the plate (holes).
      const double margin = std::min(p_.refine_margin_m, 0.5 * std::abs(step));
      cv::dilate(inside, grown_reach, k3, {-1, -1}, p_.refine_reach_px, iso, morph_border);
      cv::Mat1b feature = w.feature(roi);
      feature.setTo(0);
      for (int y = 0; y < roi.height; ++y) {
        const uint16_t* d = depth.ptr<uint16_t>(roi.y + y);
        const uint8_t* gr = grown_reach.ptr<uint8_t>(y);
        uint8_t* f = feature.ptr<uint8_t>(y);
        for (int x = 0; x < roi.width; ++x) {
          if (!gr[x]) continue;
          const int u = roi.x + x, v = roi.y + y;
          const uint16_t z = d[u];
          if (view == ViewKind::kObjects) {
            f[x] = (z != 0 && height_at(u, v, z) > cand.h_in - margin) ? 255 : 0;
          } else {  // no data in a pocket counts as sunk
            f[x] = (z == 0 || height_at(u, v, z) < cand.h_out - margin) ? 255 : 0;
          }
        }
      }
      cv::morphologyEx(feature, feature, cv::MORPH_OPEN, k3, {-1, -1}, 1, iso, morph_border);
      if (view == ViewKind::kObjects) {
        // Pixels without data (dropouts, shadows) at the rim were filled with the far side's
        // depth: let a closing decide them, so a dropout does not bite a notch in the outline.
        cv::Mat1b closed = w.closed(roi), unknown = w.unknown(roi);
        cv::compare(keep(roi), 0, unknown, cv::CMP_EQ);
        cv::morphologyEx(feature, closed, cv::MORPH_CLOSE,
                         cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}), {-1, -1}, 1, iso,
                         morph_border);
        cv::bitwise_and(closed, unknown, closed);
        cv::bitwise_or(feature, closed, feature);
      }
      RefinedOutline(feature, roi.tl(), cand);
    }
    out.push_back(std::move(cand));
  }
  return out;
}

}  // namespace kittwin::vision
