// Frame files of a rendered (or captured) view: the frame folder of frame_format/frame_folder.h
// (DIR/depth.png, DIR/color.png, DIR/camera.json, read back by src/replay and `kittwin vision`),
// DIR/truth.json (labels: part and box poses), DIR/cloud.ply (valid pixels as world points,
// binary little-endian float xyz + uchar rgb). Throws RuntimeFailure if a file cannot be written.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/depth_frame.h"
#include "common/pose.h"

namespace kittwin::render {

/// Ground-truth labels written to truth.json:
/// {"parts":[{"name","X_WP":[16]}],"box":{"X_WB":[16],"pockets":[{"part","part_name","X_WH":[16]}]}}
/// where "part" is the index into "parts" of the part the pocket is for.
struct FrameTruth {
  struct Part {
    std::string name;
    Pose X_WP = Pose::Identity();
  };
  struct Pocket {
    int part = 0;
    Pose X_WH = Pose::Identity();
  };
  std::vector<Part> parts;
  Pose X_WB = Pose::Identity();
  std::vector<Pocket> pockets;
};

/// Writes depth.png, color.png (if frame.rgb is not empty), camera.json and cloud.ply into `dir`
/// (created if missing).
void WriteFrame(const std::filesystem::path& dir, const PosedFrame& frame);

/// Writes dir/truth.json.
void WriteTruth(const std::filesystem::path& dir, const FrameTruth& truth);

/// The valid pixels of a frame as world points (m), with their colours (empty if no colour).
void FrameToCloud(const PosedFrame& frame, std::vector<Eigen::Vector3d>* points_W,
                  std::vector<std::array<uint8_t, 3>>* colours);

/// An 8-bit view of a depth frame for people: near = bright, no data = black (for looking at
/// frames; not read by anything). Writes an 8-bit grey PNG.
void WriteDepthPreview(const std::filesystem::path& png, const DepthFrame& frame);

}  // namespace kittwin::render
