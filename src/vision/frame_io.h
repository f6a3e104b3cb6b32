// Reading and writing recorded depth frames: DIR/depth.png (16-bit single-channel PNG, mm,
// 0 = no data) with DIR/camera.json ({"width","height","fx","fy","cx","cy","depth_unit_m",
// "X_WC": 16 numbers row-major}). Used by the vision command and src/replay. Every malformed
// input (empty, truncated, not PNG, not 16-bit, wrong size, all zero, bad JSON) throws
// InputError naming the file and the problem.
#pragma once

#include <cstdint>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>
#include <string_view>

#include "common/depth_frame.h"

namespace kittwin::vision {

/// The contents of camera.json.
struct CameraInfo {
  CameraIntrinsics K;
  double depth_unit_m = 0.001;
  Pose X_WC = Pose::Identity();
};

/// Parses camera.json text; `name` is used in messages. Throws InputError.
CameraInfo ParseCameraJson(std::string_view text, const std::string& name);

/// Decodes a depth PNG held in memory and pairs it with `camera`: checks the PNG signature and
/// header size (<= 8192 x 8192, equal to camera's width/height) before decoding, that it is
/// 16-bit single channel and that at least one pixel is non-zero. Depth is converted to mm
/// from camera.depth_unit_m. Throws InputError naming `name`.
PosedFrame DecodeDepthPng(std::string_view png_bytes, const CameraInfo& camera,
                          const std::string& name);

/// Reads depth.png + camera.json from disk. Throws InputError.
PosedFrame ReadPosedFrame(const std::filesystem::path& depth_png,
                          const std::filesystem::path& camera_json);

/// Writes DIR/depth.png and DIR/camera.json (depth_unit_m 0.001) for `frame`.
void WritePosedFrame(const PosedFrame& frame, const std::filesystem::path& dir);

/// camera.json text for a frame's intrinsics and pose.
std::string CameraJson(const CameraIntrinsics& K, const Pose& X_WC);

/// The depth of a frame as a CV_16UC1 Mat (a copy).
cv::Mat DepthMat(const DepthFrame& frame);

}  // namespace kittwin::vision
