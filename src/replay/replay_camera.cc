#include "replay/replay_camera.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::replay {
namespace fs = std::filesystem;

namespace {

double Number(const nlohmann::json& j, const char* key, const fs::path& file) {
  if (!j.contains(key) || !j[key].is_number()) {
    throw InputError(file.string() + ": key '" + key + "' is missing or not a number");
  }
  return j[key].get<double>();
}

}  // namespace

RecordedFrame ReadRecordedFrame(const fs::path& dir) {
  const fs::path json_path = dir / "camera.json";
  const fs::path depth_path = dir / "depth.png";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadTextFile(json_path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_path.string() + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError(json_path.string() + ": not a JSON object");
  RecordedFrame r;
  CameraIntrinsics& K = r.frame.K;
  K.width = static_cast<int>(Number(j, "width", json_path));
  K.height = static_cast<int>(Number(j, "height", json_path));
  K.fx = Number(j, "fx", json_path);
  K.fy = Number(j, "fy", json_path);
  K.cx = Number(j, "cx", json_path);
  K.cy = Number(j, "cy", json_path);
  if (K.width <= 0 || K.height <= 0 || !(K.fx > 0) || !(K.fy > 0)) {
    throw InputError(json_path.string() + ": width, height, fx and fy must be positive");
  }
  double unit_m = 0.001;
  if (j.contains("depth_unit_m")) unit_m = Number(j, "depth_unit_m", json_path);
  if (!(unit_m > 0)) throw InputError(json_path.string() + ": key 'depth_unit_m' must be > 0");
  if (j.contains("X_WC")) {
    const auto& m = j["X_WC"];
    if (!m.is_array() || m.size() != 16) {
      throw InputError(json_path.string() + ": key 'X_WC' must be 16 numbers (row-major 4x4)");
    }
    std::array<double, 16> a{};
    for (int i = 0; i < 16; ++i) {
      if (!m[i].is_number()) throw InputError(json_path.string() + ": key 'X_WC': not a number");
      a[i] = m[i].get<double>();
    }
    r.X_WC = FromRowMajor(a);
  }
  if (j.contains("timestamp_us") && j["timestamp_us"].is_number_integer()) {
    r.frame.timestamp_us = j["timestamp_us"].get<int64_t>();
  }
  if (!fs::exists(depth_path)) throw InputError(depth_path.string() + ": file not found");
  const cv::Mat depth = cv::imread(depth_path.string(), cv::IMREAD_UNCHANGED);
  if (depth.empty()) throw InputError(depth_path.string() + ": cannot be read as an image");
  if (depth.type() != CV_16UC1) {
    throw InputError(depth_path.string() + ": must be a 16-bit single-channel PNG (mm)");
  }
  if (depth.cols != K.width || depth.rows != K.height) {
    throw InputError(depth_path.string() + ": is " + std::to_string(depth.cols) + "x" +
                     std::to_string(depth.rows) + " but camera.json says " +
                     std::to_string(K.width) + "x" + std::to_string(K.height));
  }
  r.frame.depth_mm.resize(static_cast<size_t>(K.width) * K.height);
  const double to_mm = unit_m / 0.001;
  for (int v = 0; v < K.height; ++v) {
    const uint16_t* row = depth.ptr<uint16_t>(v);
    for (int u = 0; u < K.width; ++u) {
      const double mm = row[u] * to_mm;
      r.frame.depth_mm[static_cast<size_t>(v) * K.width + u] =
          static_cast<uint16_t>(std::min(65535.0, std::round(mm)));
    }
  }
  const fs::path color_path = dir / "color.png";
  if (fs::exists(color_path)) {
    const cv::Mat bgr = cv::imread(color_path.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw InputError(color_path.string() + ": cannot be read as an image");
    if (bgr.cols == K.width && bgr.rows == K.height) {
      cv::Mat rgb;
      cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
      r.frame.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
    }
  }
  return r;
}

std::vector<fs::path> ListRecordedFrames(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": not a directory");
  if (fs::exists(dir / "depth.png")) return {dir};
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_directory() && fs::exists(e.path() / "depth.png")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) {
    throw InputError(dir.string() + ": holds no depth.png, nor subfolders with one");
  }
  return out;
}

ReplayCamera::ReplayCamera(const fs::path& dir, bool loop)
    : frames_(ListRecordedFrames(dir)), loop_(loop) {
  K_ = ReadRecordedFrame(frames_.front()).frame.K;
}

DepthFrame ReplayCamera::DoCapture() {
  if (next_ >= frames_.size()) {
    if (!loop_) {
      throw RuntimeFailure("replay camera: all " + std::to_string(frames_.size()) +
                           " recorded frames have been played");
    }
    next_ = 0;
  }
  RecordedFrame r = ReadRecordedFrame(frames_[next_]);
  if (r.frame.timestamp_us == 0) r.frame.timestamp_us = static_cast<int64_t>(next_) * 33333;
  ++next_;
  last_X_WC_ = r.X_WC;
  K_ = r.frame.K;
  return std::move(r.frame);
}

}  // namespace kittwin::replay
