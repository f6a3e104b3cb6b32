// libFuzzer target: arbitrary bytes as a raw depth frame straight into the pipeline (no PNG
// decoder in the way, so every input reaches detection). The first 12 bytes pick the frame's
// size (8..127 x 8..107), intrinsics, camera pose (height 0.3-2.8 m, tilt, yaw), the view and
// how the rest is read: raw little-endian uint16 mm, or a plane at 0.6-1.1 m plus signed steps
// (byte 0 = no data), which gives parts, pockets, shadows and flying pixels. Detection, matching,
// PCA and both ICP modes run; a bad input may only end in kittwin::InputError.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/error.h"
#include "vision/pipeline.h"

namespace {

uint8_t At(const uint8_t* data, size_t size, size_t i) { return i < size ? data[i] : 0; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace kittwin;
  using namespace kittwin::vision;
  auto b = [&](size_t i) { return At(data, size, i); };
  PosedFrame f;
  CameraIntrinsics& K = f.frame.K;
  K.width = 8 + b(0) % 120;
  K.height = 8 + b(1) % 100;
  K.fx = 20.0 + b(2);
  K.fy = K.fx * (0.8 + b(3) / 640.0);
  K.cx = K.width / 2.0 + (b(4) - 128) / 16.0;
  K.cy = K.height / 2.0 + (b(5) - 128) / 16.0;
  const double z = 0.3 + b(6) / 100.0;
  f.X_WC = PoseFromXyzRpy(0.0, 0.0, z, M_PI + (b(7) - 128) / 256.0, (b(8) - 128) / 256.0,
                          b(9) / 40.0);
  const int view = b(10) % 3;
  const bool stepped = (b(10) / 3) % 2 == 1;
  VisionParams p;
  if (b(11) & 1) p.range.near_cut_m = 0.0;
  if (b(11) & 2) p.edges.median_px = 3;
  const size_t n = static_cast<size_t>(K.width) * K.height;
  f.frame.depth_mm.resize(n);
  const size_t rest = size > 12 ? size - 12 : 0;
  const uint8_t* body = data + std::min<size_t>(size, 12);
  const uint16_t plane = static_cast<uint16_t>(600 + 2 * b(12));
  for (size_t i = 0; i < n; ++i) {
    if (rest == 0) {
      f.frame.depth_mm[i] = plane;
    } else if (stepped) {
      const uint8_t s = body[i % rest];
      f.frame.depth_mm[i] = s == 0 ? 0 : static_cast<uint16_t>(plane + (static_cast<int>(s) - 128) / 2);
    } else {
      const size_t j = (2 * i) % rest;
      f.frame.depth_mm[i] = static_cast<uint16_t>(body[j] | (body[(j + 1) % rest] << 8));
    }
  }
  try {
    const Pipeline pipe(p);
    const DetectionResult r =
        view == 2 ? pipe.DetectBoth(f)
                  : pipe.Detect(f, view == 0 ? ViewKind::kObjects : ViewKind::kHoles);
    for (const auto& d : r.detections) (void)pipe.PrincipalAxis(d);
    // Objects against holes, and (so ICP always runs) objects against themselves.
    auto objects = r.Of(ViewKind::kObjects), holes = r.Of(ViewKind::kHoles);
    if (holes.empty()) holes = objects;
    for (MatchMode mode : {MatchMode::kPaper, MatchMode::kGlobal}) {
      const MatchResult m = pipe.Match(objects, holes, mode);
      for (const auto& mt : m.matches) {
        const Detection* o = nullptr;
        const Detection* h = nullptr;
        for (const auto& d : objects)
          if (d.id == mt.object) o = &d;
        for (const auto& d : holes)
          if (d.id == mt.hole) h = &d;
        if (o && h) {
          (void)pipe.HoleRotation(*o, *h, IcpMode::kPaper);
          (void)pipe.HoleRotation(*o, *h, IcpMode::kRobust);
        }
      }
    }
  } catch (const InputError&) {
  }
  return 0;
}
