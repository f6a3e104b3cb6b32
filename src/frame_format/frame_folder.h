// The recorded-frame folder, the one format that `kittwin render` and the vision dump write and
// src/replay and `kittwin vision` read: DIR/depth.png (16-bit greyscale PNG, depth in
// depth_unit_m, 0 = no data, at least one pixel set), DIR/camera.json ({"width", "height": integers
// in [1, 8192], "fx", "fy" > 0, "cx", "cy", optional "depth_unit_m" in (0, 1] (default 0.001),
// optional "X_WC": 16 numbers row-major, a rigid transform, optional integer "timestamp_us"}) and
// optionally DIR/color.png (8-bit colour, the depth's size). X_WC is optional because a real
// capture need not know where its camera was; a reader that needs it (ReadPosedFrame) demands
// it. Every broken file throws InputError naming the file and the key or problem.
#pragma once

#include <cstdint>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/depth_frame.h"

namespace kittwin::frame_format {

/// The contents of camera.json.
struct CameraInfo {
  CameraIntrinsics K;
  double depth_unit_m = 0.001;
  std::optional<Pose> X_WC;   // absent when the capture did not know it
  int64_t timestamp_us = 0;   // 0 when absent
};

/// One frame folder read back: depth in mm (+ colour if color.png exists) and the recorded pose.
struct RecordedFrame {
  DepthFrame frame;
  std::optional<Pose> X_WC;
};

/// Parses camera.json text; `name` is used in messages. Throws InputError.
CameraInfo ParseCameraJson(std::string_view text, const std::string& name);

/// camera.json text for a frame's intrinsics and pose (depth_unit_m 0.001).
std::string CameraJson(const CameraIntrinsics& K, const Pose& X_WC);

/// Decodes a depth PNG held in memory against `camera`: checks the PNG signature and header
/// (size <= 8192 x 8192 and equal to the camera's, 16-bit greyscale) before decoding, and that
/// one pixel at least is non-zero. Depth is converted to mm from camera.depth_unit_m; the frame
/// gets camera.K and camera.timestamp_us. Throws InputError naming `name`.
DepthFrame DecodeDepthPng(std::string_view png_bytes, const CameraInfo& camera,
                          const std::string& name);

/// Reads DIR/camera.json, DIR/depth.png and, if it exists, DIR/color.png. Throws InputError.
RecordedFrame ReadFrameFolder(const std::filesystem::path& dir);

/// Reads a depth PNG and its camera.json given by path; camera.json must hold X_WC here.
/// Throws InputError.
PosedFrame ReadPosedFrame(const std::filesystem::path& depth_png,
                          const std::filesystem::path& camera_json);

/// The frame folders of a recording: DIR itself if it holds depth.png, else its subfolders that
/// do, sorted by name. Throws InputError if DIR is not a directory or there are none.
std::vector<std::filesystem::path> ListFrameFolders(const std::filesystem::path& dir);

/// Writes DIR/depth.png, DIR/color.png (if frame.rgb is not empty) and DIR/camera.json, DIR
/// created if missing. Sizes that disagree with the intrinsics are a broken invariant (DEMAND);
/// a file that cannot be written throws RuntimeFailure (InputError if DIR is a file).
void WriteFrameFolder(const std::filesystem::path& dir, const PosedFrame& frame);

/// The depth of a frame as a CV_16UC1 Mat (a copy).
cv::Mat DepthMat(const DepthFrame& frame);

}  // namespace kittwin::frame_format
