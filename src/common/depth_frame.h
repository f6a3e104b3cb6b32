// A depth + colour frame as a real Carmine delivers it, and the pinhole intrinsics. Depth is
// uint16 millimetres, 0 = no data, row-major; colour is 8-bit RGB, row-major. Camera frame as
// OpenCV's: x right, y down, z forward. Shared by render, vision and hw (no OpenCV types here).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "common/pose.h"

namespace kittwin {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
};

struct DepthFrame {
  CameraIntrinsics K;
  std::vector<uint16_t> depth_mm;  // width*height, 0 = no data
  std::vector<uint8_t> rgb;        // width*height*3, may be empty
  int64_t timestamp_us = 0;
  uint16_t at(int u, int v) const { return depth_mm[static_cast<size_t>(v) * K.width + u]; }
};

/// A frame with the pose of the camera in the world when it was taken (from the arm's state and
/// the hand-eye transform: never from the simulator).
struct PosedFrame {
  DepthFrame frame;
  Pose X_WC = Pose::Identity();
};

}  // namespace kittwin
