#include "render/frame_writer.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "common/file_io.h"
#include "frame_format/frame_folder.h"

namespace kittwin::render {
namespace {

nlohmann::json PoseJson(const Pose& X) {
  const auto m = ToRowMajor(X);
  return nlohmann::json(std::vector<double>(m.begin(), m.end()));
}

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes))
    throw RuntimeFailure("frame writer: cannot encode " + path.string());
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

void CheckFrame(const DepthFrame& f) {
  const size_t n = static_cast<size_t>(f.K.width) * f.K.height;
  KITTWIN_DEMAND_MSG(f.K.width > 0 && f.K.height > 0 && f.depth_mm.size() == n,
                     "frame writer: depth size does not match the intrinsics");
  KITTWIN_DEMAND_MSG(f.rgb.empty() || f.rgb.size() == 3 * n,
                     "frame writer: colour size does not match the intrinsics");
}

}  // namespace

void FrameToCloud(const PosedFrame& pf, std::vector<Eigen::Vector3d>* points_W,
                  std::vector<std::array<uint8_t, 3>>* colours) {
  const DepthFrame& f = pf.frame;
  CheckFrame(f);
  points_W->clear();
  if (colours) colours->clear();
  for (int v = 0; v < f.K.height; ++v) {
    for (int u = 0; u < f.K.width; ++u) {
      const uint16_t d = f.at(u, v);
      if (d == 0) continue;
      const double z = d * 0.001;
      const Eigen::Vector3d p_C(z * (u - f.K.cx) / f.K.fx, z * (v - f.K.cy) / f.K.fy, z);
      points_W->push_back(pf.X_WC * p_C);
      if (colours) {
        const size_t i = 3 * (static_cast<size_t>(v) * f.K.width + u);
        if (f.rgb.empty())
          colours->push_back({200, 200, 200});
        else
          colours->push_back({f.rgb[i], f.rgb[i + 1], f.rgb[i + 2]});
      }
    }
  }
}

void WriteFrame(const std::filesystem::path& dir, const PosedFrame& pf) {
  frame_format::WriteFrameFolder(dir, pf);
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<uint8_t, 3>> cols;
  FrameToCloud(pf, &pts, &cols);
  std::string ply =
      "ply\nformat binary_little_endian 1.0\ncomment kittwin frame, world frame, m\n"
      "element vertex " +
      std::to_string(pts.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  const size_t header = ply.size();
  ply.resize(header + pts.size() * 15);
  char* p = ply.data() + header;
  for (size_t i = 0; i < pts.size(); ++i) {
    const float xyz[3] = {static_cast<float>(pts[i].x()), static_cast<float>(pts[i].y()),
                          static_cast<float>(pts[i].z())};
    std::memcpy(p, xyz, 12);  // x86-64 and aarch64 are little-endian
    std::memcpy(p + 12, cols[i].data(), 3);
    p += 15;
  }
  WriteFileAtomic(dir / "cloud.ply", ply);
}

void WriteTruth(const std::filesystem::path& dir, const FrameTruth& t) {
  EnsureDirectory(dir);
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& p : t.parts) parts.push_back({{"name", p.name}, {"X_WP", PoseJson(p.X_WP)}});
  nlohmann::json pockets = nlohmann::json::array();
  for (const auto& h : t.pockets) {
    nlohmann::json j = {{"part", h.part}, {"X_WH", PoseJson(h.X_WH)}};
    if (h.part >= 0 && h.part < static_cast<int>(t.parts.size()))
      j["part_name"] = t.parts[h.part].name;
    pockets.push_back(j);
  }
  nlohmann::json truth = {{"parts", parts},
                          {"box", {{"X_WB", PoseJson(t.X_WB)}, {"pockets", pockets}}}};
  WriteFileAtomic(dir / "truth.json", truth.dump(2) + "\n");
}

void WriteDepthPreview(const std::filesystem::path& png, const DepthFrame& f) {
  CheckFrame(f);
  uint16_t lo = 65535, hi = 0;
  for (uint16_t d : f.depth_mm)
    if (d) lo = std::min(lo, d), hi = std::max(hi, d);
  cv::Mat out(f.K.height, f.K.width, CV_8UC1, cv::Scalar(0));
  const double span = hi > lo ? hi - lo : 1;
  for (int v = 0; v < f.K.height; ++v)
    for (int u = 0; u < f.K.width; ++u) {
      const uint16_t d = f.at(u, v);
      if (d) out.at<uint8_t>(v, u) = static_cast<uint8_t>(255 - 215.0 * (d - lo) / span);
    }
  WritePng(png, out);
}

}  // namespace kittwin::render
