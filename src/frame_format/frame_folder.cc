#include "frame_format/frame_folder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::frame_format {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxSide = 8192;

double Number(const nlohmann::json& j, const char* key, const std::string& name) {
  if (!j.contains(key)) throw InputError(name + ": missing key '" + key + "'");
  const auto& v = j.at(key);
  if (!v.is_number()) throw InputError(name + ": key '" + key + "' is not a number: " + v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(name + ": key '" + key + "' is not finite");
  return d;
}

int Side(const nlohmann::json& j, const char* key, const std::string& name) {
  const double d = Number(j, key, name);
  if (d != std::floor(d) || d < 1 || d > kMaxSide) {
    std::ostringstream ss;
    ss << name << ": key '" << key << "' value " << d << " is not an integer in [1, " << kMaxSide
       << "]";
    throw InputError(ss.str());
  }
  return static_cast<int>(d);
}

// X_WC: 16 finite numbers, row-major, last row 0 0 0 1, an orthonormal right-handed rotation.
Pose ParsePose(const nlohmann::json& x, const std::string& name) {
  if (!x.is_array() || x.size() != 16) {
    throw InputError(name + ": key 'X_WC' must be an array of 16 numbers (row-major 4x4)");
  }
  std::array<double, 16> m{};
  for (int i = 0; i < 16; ++i) {
    if (!x[i].is_number() || !std::isfinite(x[i].get<double>())) {
      throw InputError(name + ": key 'X_WC' element " + std::to_string(i) + " is not a number");
    }
    m[i] = x[i].get<double>();
  }
  if (std::abs(m[12]) > 1e-6 || std::abs(m[13]) > 1e-6 || std::abs(m[14]) > 1e-6 ||
      std::abs(m[15] - 1) > 1e-6) {
    throw InputError(name + ": key 'X_WC' last row must be 0 0 0 1");
  }
  const Pose X_WC = FromRowMajor(m);
  const Eigen::Matrix3d R = X_WC.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() < 0) {
    throw InputError(name + ": key 'X_WC' rotation is not orthonormal");
  }
  return X_WC;
}

uint32_t BigEndian32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

// The PNG header's checks, before anything is decoded.
void CheckPngHeader(std::string_view png, const CameraIntrinsics& K, const std::string& name) {
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.empty()) throw InputError(name + ": the file is empty");
  const auto* b = reinterpret_cast<const unsigned char*>(png.data());
  if (png.size() < 33 || std::memcmp(b, kSig, 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) {
    throw InputError(name + ": not a PNG file (bad signature or header)");
  }
  const uint32_t w = BigEndian32(b + 16), h = BigEndian32(b + 20);
  const int bit_depth = b[24], colour_type = b[25];
  if (w == 0 || h == 0 || w > kMaxSide || h > kMaxSide) {
    throw InputError(name + ": PNG size " + std::to_string(w) + "x" + std::to_string(h) +
                     " is out of range");
  }
  if (static_cast<int>(w) != K.width || static_cast<int>(h) != K.height) {
    throw InputError(name + ": PNG size " + std::to_string(w) + "x" + std::to_string(h) +
                     " differs from the camera's " + std::to_string(K.width) + "x" +
                     std::to_string(K.height));
  }
  if (bit_depth != 16 || colour_type != 0) {
    throw InputError(name + ": depth PNG must be 16-bit greyscale, got bit depth " +
                     std::to_string(bit_depth) + ", colour type " + std::to_string(colour_type));
  }
}

cv::Mat Decode(std::string_view png, int flags, const std::string& name) {
  cv::Mat img;
  try {
    const cv::Mat buf(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data()));
    img = cv::imdecode(buf, flags);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot decode PNG: " + e.what());
  }
  if (img.empty()) throw InputError(name + ": cannot decode PNG (truncated or corrupt)");
  return img;
}

// color.png as RGB bytes; it must be an image of the camera's size.
std::vector<uint8_t> ReadColour(const fs::path& path, const CameraIntrinsics& K) {
  const std::string name = path.string();
  const std::string bytes = ReadTextFile(path);
  if (bytes.empty()) throw InputError(name + ": the file is empty");
  const cv::Mat bgr = Decode(bytes, cv::IMREAD_COLOR, name);
  if (bgr.cols != K.width || bgr.rows != K.height) {
    throw InputError(name + ": is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                     " but the camera's size is " + std::to_string(K.width) + "x" +
                     std::to_string(K.height));
  }
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return std::vector<uint8_t>(rgb.data, rgb.data + rgb.total() * 3);
}

void WritePng(const fs::path& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    throw RuntimeFailure("frame folder: cannot encode " + path.string());
  }
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace

CameraInfo ParseCameraJson(std::string_view text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError(name + ": the top level is not a JSON object");
  CameraInfo c;
  c.K.width = Side(j, "width", name);
  c.K.height = Side(j, "height", name);
  c.K.fx = Number(j, "fx", name);
  c.K.fy = Number(j, "fy", name);
  c.K.cx = Number(j, "cx", name);
  c.K.cy = Number(j, "cy", name);
  for (const char* key : {"fx", "fy"}) {
    if (j.at(key).get<double>() <= 0) {
      throw InputError(name + ": key '" + key + "' must be positive, got " + j.at(key).dump());
    }
  }
  if (j.contains("depth_unit_m")) {
    c.depth_unit_m = Number(j, "depth_unit_m", name);
    if (c.depth_unit_m <= 0 || c.depth_unit_m > 1) {
      throw InputError(name + ": key 'depth_unit_m' must be in (0, 1], got " +
                       j.at("depth_unit_m").dump());
    }
  }
  if (j.contains("X_WC")) c.X_WC = ParsePose(j.at("X_WC"), name);
  if (j.contains("timestamp_us")) {
    const auto& t = j.at("timestamp_us");
    if (!t.is_number_integer()) {
      throw InputError(name + ": key 'timestamp_us' is not an integer: " + t.dump());
    }
    c.timestamp_us = t.get<int64_t>();
  }
  return c;
}

std::string CameraJson(const CameraIntrinsics& K, const Pose& X_WC) {
  nlohmann::json j;
  j["width"] = K.width;
  j["height"] = K.height;
  j["fx"] = K.fx;
  j["fy"] = K.fy;
  j["cx"] = K.cx;
  j["cy"] = K.cy;
  j["depth_unit_m"] = 0.001;
  const auto m = ToRowMajor(X_WC);
  j["X_WC"] = std::vector<double>(m.begin(), m.end());
  return j.dump(2) + "\n";
}

DepthFrame DecodeDepthPng(std::string_view png, const CameraInfo& camera,
                          const std::string& name) {
  CheckPngHeader(png, camera.K, name);
  const cv::Mat img = Decode(png, cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH, name);
  if (img.type() != CV_16UC1) throw InputError(name + ": depth PNG is not 16-bit single channel");
  if (img.cols != camera.K.width || img.rows != camera.K.height) {
    throw InputError(name + ": decoded size differs from the camera's");
  }
  if (cv::countNonZero(img) == 0) throw InputError(name + ": all pixels are zero (no depth data)");
  DepthFrame f;
  f.K = camera.K;
  f.timestamp_us = camera.timestamp_us;
  f.depth_mm.resize(static_cast<size_t>(img.cols) * img.rows);
  const double scale = camera.depth_unit_m / 0.001;
  for (int v = 0; v < img.rows; ++v) {
    const uint16_t* row = img.ptr<uint16_t>(v);
    uint16_t* out = f.depth_mm.data() + static_cast<size_t>(v) * img.cols;
    if (scale == 1.0) {
      std::memcpy(out, row, sizeof(uint16_t) * img.cols);
    } else {
      for (int u = 0; u < img.cols; ++u) {
        out[u] = static_cast<uint16_t>(std::min(65535.0, std::round(row[u] * scale)));
      }
    }
  }
  return f;
}

RecordedFrame ReadFrameFolder(const fs::path& dir) {
  const fs::path json_path = dir / "camera.json", depth_path = dir / "depth.png";
  const CameraInfo camera = ParseCameraJson(ReadTextFile(json_path), json_path.string());
  RecordedFrame r;
  r.frame = DecodeDepthPng(ReadTextFile(depth_path), camera, depth_path.string());
  r.X_WC = camera.X_WC;
  const fs::path color_path = dir / "color.png";
  if (fs::exists(color_path)) r.frame.rgb = ReadColour(color_path, camera.K);
  return r;
}

PosedFrame ReadPosedFrame(const fs::path& depth_png, const fs::path& camera_json) {
  const CameraInfo camera = ParseCameraJson(ReadTextFile(camera_json), camera_json.string());
  if (!camera.X_WC) {
    throw InputError(camera_json.string() + ": missing key 'X_WC' (the camera pose is needed here)");
  }
  PosedFrame f;
  f.frame = DecodeDepthPng(ReadTextFile(depth_png), camera, depth_png.string());
  f.X_WC = *camera.X_WC;
  return f;
}

std::vector<fs::path> ListFrameFolders(const fs::path& dir) {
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

cv::Mat DepthMat(const DepthFrame& frame) {
  KITTWIN_DEMAND(frame.depth_mm.size() == static_cast<size_t>(frame.K.width) * frame.K.height);
  cv::Mat m(frame.K.height, frame.K.width, CV_16UC1);
  std::memcpy(m.data, frame.depth_mm.data(), frame.depth_mm.size() * sizeof(uint16_t));
  return m;
}

void WriteFrameFolder(const fs::path& dir, const PosedFrame& pf) {
  const DepthFrame& f = pf.frame;
  const size_t n = static_cast<size_t>(f.K.width) * f.K.height;
  KITTWIN_DEMAND_MSG(f.K.width > 0 && f.K.height > 0 && f.depth_mm.size() == n,
                     "frame folder: depth size does not match the intrinsics");
  KITTWIN_DEMAND_MSG(f.rgb.empty() || f.rgb.size() == 3 * n,
                     "frame folder: colour size does not match the intrinsics");
  EnsureDirectory(dir);
  WritePng(dir / "depth.png", DepthMat(f));
  if (!f.rgb.empty()) {
    const cv::Mat rgb(f.K.height, f.K.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    WritePng(dir / "color.png", bgr);
  }
  WriteFileAtomic(dir / "camera.json", CameraJson(f.K, pf.X_WC));
}

}  // namespace kittwin::frame_format
