// Drawing of the debug pictures (BGR, 8-bit): depth as grey, detections with centres and ids,
// rejected candidates with their rule, matches colour-coded, PCA axes, ICP clouds. No I/O.
#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "common/depth_frame.h"
#include "vision/detection.h"
#include "vision/icp.h"

namespace kittwin::vision {

/// Depth (CV_16UC1, mm) as grey, near = bright, where `mask` (optional) is set; else black.
cv::Mat DepthPicture(const cv::Mat& depth_mm, const cv::Mat1b& mask = cv::Mat1b());

/// A distinct colour for index i.
cv::Scalar Palette(int i);

/// Accepted outlines (green, with centre dot and id) and rejected ones (red, with rule name).
void DrawDetections(cv::Mat& bgr, const std::vector<Detection>& detections,
                    const std::vector<Rejection>& rejected);

/// What the caller knows of a matched pair (the pipeline does not know which part is which).
enum class MatchVerdict { kUnknown, kRight, kWrong };

/// Matched pairs, numbered 1, 2, ... in `matches`' order at the object's and the hole's centre;
/// each outline a black band under a coloured core, so it shows on any part, table or box.
/// By `verdicts` (one per match; missing ones unknown): right pairs white, wrong ones magenta and
/// dashed with "wrong" by the hole's number (a legend says so), unknown ones a colour per pair.
/// `same_image` draws lines between object and hole centres. The object picture is left, the
/// hole picture right when they differ.
cv::Mat DrawMatches(const cv::Mat& objects_bgr, const std::vector<Detection>& objects,
                    const cv::Mat& holes_bgr, const std::vector<Detection>& holes,
                    const MatchResult& matches, bool same_image,
                    const std::vector<MatchVerdict>& verdicts = {});

/// Principal axes of each detection (major red, minor blue), "no axis" for round ones.
void DrawPca(cv::Mat& bgr, const std::vector<Detection>& detections, const CameraIntrinsics& K,
             const Pose& X_WC);

/// Object cloud (red) and hole cloud (green) before (left) and after (right) the ICP rotation.
cv::Mat DrawIcp(const IcpResult& r);

}  // namespace kittwin::vision
