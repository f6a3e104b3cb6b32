// libFuzzer target: arbitrary bytes as a depth PNG (with a small fixed camera) and as camera.json
// text; a frame that decodes goes through the whole detection pipeline. Bad input must end in
// kittwin::InputError, never a crash, a leak or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/error.h"
#include "frame_format/frame_folder.h"
#include "vision/pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace kittwin;
  using namespace kittwin::vision;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // The first byte splits the input: camera.json text, then the PNG.
  const size_t split = size ? std::min<size_t>(size, data[0]) : 0;
  try {
    (void)frame_format::ParseCameraJson(bytes.substr(split > 0 ? 1 : 0, split > 0 ? split - 1 : 0), "fuzz.json");
  } catch (const InputError&) {
  }
  frame_format::CameraInfo cam;
  cam.K = {64, 48, 58.0, 58.0, 31.5, 23.5};
  Pose X_WC = Pose::Identity();
  X_WC.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  X_WC.translation() << 0, 0, 0.9;
  for (std::string_view png : {bytes, bytes.substr(split)}) {
    try {
      const PosedFrame f{frame_format::DecodeDepthPng(png, cam, "fuzz.png"), X_WC};
      VisionParams p;
      p.range.near_cut_m = 0.0;
      const Pipeline pipe(p);
      const auto r = pipe.DetectBoth(f);
      const auto m = pipe.Match(r.Of(ViewKind::kObjects), r.Of(ViewKind::kHoles), MatchMode::kGlobal);
      for (const auto& mt : m.matches) {
        for (const auto& o : r.detections)
          for (const auto& h : r.detections)
            if (o.id == mt.object && h.id == mt.hole) (void)pipe.HoleRotation(o, h, IcpMode::kRobust);
      }
    } catch (const InputError&) {
    }
  }
  return 0;
}
