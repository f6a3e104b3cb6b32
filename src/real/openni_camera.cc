#include "real/openni_camera.h"

#include <OpenNI.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <thread>

#include "common/error.h"
#include "common/log.h"

namespace kittwin::real {

struct OpenniCamera::Impl {
  openni::Device device;
  openni::VideoStream depth;
  openni::VideoStream colour;
  bool initialised = false;
  bool has_colour = false;
  CameraIntrinsics K;
  // .oni playback state.
  bool file = false;
  int num_frames = 0;       // depth frames in the recording (0 = unknown)
  int last_index = 0;       // frame index of the last depth frame returned
  int64_t period_us = 0;    // one frame period of the recording
  int64_t last_raw_us = 0;  // timestamp of the last frame as the file has it
  int64_t offset_us = 0;    // added to file timestamps so that looped playback keeps increasing
  bool any_frame = false;
};

namespace {

std::string OniError(const std::string& what) {
  const char* e = openni::OpenNI::getExtendedError();
  return what + (e && *e ? std::string(": ") + e : std::string());
}

// OpenNI waits take whole milliseconds; never less than 0 (= do not wait).
int RemainingMs(std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
      deadline - std::chrono::steady_clock::now());
  return left.count() <= 0 ? 0 : static_cast<int>((left.count() + 999) / 1000);
}

bool SetMode(openni::VideoStream& stream, int w, int h, int fps, openni::PixelFormat format) {
  openni::VideoMode mode = stream.getVideoMode();
  mode.setResolution(w, h);
  mode.setFps(fps);
  mode.setPixelFormat(format);
  return stream.setVideoMode(mode) == openni::STATUS_OK;
}

}  // namespace

OpenniCamera::OpenniCamera(OpenniConfig config) : config_(std::move(config)) {}

OpenniCamera::~OpenniCamera() { Close(); }

bool OpenniCamera::is_open() const { return impl_ && impl_->depth.isValid(); }

bool OpenniCamera::is_file() const { return impl_ && impl_->device.isFile(); }

void OpenniCamera::Open() {
  Close();
  impl_ = std::make_unique<Impl>();
  const std::string name = config_.device.empty() ? "any" : config_.device;
  const std::string where = "camera '" + name + "'";
  if (openni::OpenNI::initialize() != openni::STATUS_OK) {
    impl_.reset();
    throw RuntimeFailure(OniError(where + ": OpenNI2 initialisation failed"));
  }
  impl_->initialised = true;
  const char* uri = (name == "any") ? openni::ANY_DEVICE : name.c_str();
  if (impl_->device.open(uri) != openni::STATUS_OK) {
    const std::string m = OniError(
        where + (name == "any" ? ": no OpenNI2 device found (is the Carmine plugged in and "
                                 "powered, and may this user open its USB device?)"
                               : ": cannot open the device or .oni file"));
    Close();
    throw RuntimeFailure(m);
  }
  const bool is_file_path = impl_->device.isFile();
  if (impl_->depth.create(impl_->device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
    const std::string m = OniError(where + ": the device has no depth sensor");
    Close();
    throw RuntimeFailure(m);
  }
  if (!is_file_path && !SetMode(impl_->depth, config_.width, config_.height, config_.fps,
                                openni::PIXEL_FORMAT_DEPTH_1_MM)) {
    const std::string m = OniError(where + ": depth mode " + std::to_string(config_.width) + "x" +
                                   std::to_string(config_.height) + " at " +
                                   std::to_string(config_.fps) + " fps, 1 mm, not supported");
    Close();
    throw RuntimeFailure(m);
  }
  if (config_.colour && impl_->device.hasSensor(openni::SENSOR_COLOR) &&
      impl_->colour.create(impl_->device, openni::SENSOR_COLOR) == openni::STATUS_OK) {
    if (is_file_path || SetMode(impl_->colour, config_.width, config_.height, config_.fps,
                                openni::PIXEL_FORMAT_RGB888)) {
      impl_->has_colour = impl_->colour.start() == openni::STATUS_OK;
    } else {
      KITTWIN_LOG(kWarn, where << ": colour mode not supported; depth only");
    }
  } else if (config_.colour) {
    KITTWIN_LOG(kWarn, where << ": no colour stream; depth only");
  }
  if (config_.registration && impl_->has_colour &&
      impl_->device.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR)) {
    impl_->device.setImageRegistrationMode(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR);
  }
  if (is_file_path && impl_->device.getPlaybackControl()) {
    impl_->device.getPlaybackControl()->setRepeatEnabled(config_.oni_repeat);
  }
  if (impl_->depth.start() != openni::STATUS_OK) {
    const std::string m = OniError(where + ": cannot start the depth stream");
    Close();
    throw RuntimeFailure(m);
  }
  const openni::VideoMode mode = impl_->depth.getVideoMode();
  if (mode.getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM &&
      mode.getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_100_UM) {
    const int format = mode.getPixelFormat();
    Close();
    throw RuntimeFailure(where + ": depth pixel format " + std::to_string(format) +
                         " is not supported (DEPTH_1_MM or DEPTH_100_UM)");
  }
  CameraIntrinsics K;
  K.width = mode.getResolutionX();
  K.height = mode.getResolutionY();
  double hfov = impl_->depth.getHorizontalFieldOfView();
  double vfov = impl_->depth.getVerticalFieldOfView();
  if (!(hfov > 0 && vfov > 0 && hfov < M_PI && vfov < M_PI)) {
    const auto [h_deg, v_deg] = config_.fov_deg;
    if (!(h_deg > 0 && h_deg < 180 && v_deg > 0 && v_deg < 180)) {
      const bool unset = h_deg == 0 && v_deg == 0;
      Close();
      throw RuntimeFailure(
          where + ": the " + (is_file_path ? "recording" : "device") +
          " reports no field of view and camera.fov_deg " +
          (unset ? std::string("is not set (give hfov,vfov in degrees; a Carmine 1.09 is about "
                               "57.5,45)")
                 : "must be two angles in (0, 180) deg"));
    }
    hfov = h_deg * M_PI / 180.0;
    vfov = v_deg * M_PI / 180.0;
    KITTWIN_LOG(kWarn, where << ": no field of view from the "
                             << (is_file_path ? "recording" : "device") << "; using camera.fov_deg "
                             << h_deg << " x " << v_deg << " deg");
  }
  K.fx = K.width / (2.0 * std::tan(hfov / 2.0));
  K.fy = K.height / (2.0 * std::tan(vfov / 2.0));
  K.cx = K.width / 2.0;
  K.cy = K.height / 2.0;
  impl_->K = K;
  if (is_file_path) {
    impl_->file = true;
    openni::PlaybackControl* playback = impl_->device.getPlaybackControl();
    impl_->num_frames = playback ? std::max(0, playback->getNumberOfFrames(impl_->depth)) : 0;
    impl_->period_us = mode.getFps() > 0 ? 1000000 / mode.getFps() : 33333;
  }
  KITTWIN_LOG(
      kInfo, where << ": depth " << K.width << "x" << K.height << ", fx " << K.fx << ", fy " << K.fy
                   << (impl_->has_colour ? ", with colour" : ", depth only")
                   << (impl_->file ? ", .oni of " + std::to_string(impl_->num_frames) + " frames"
                                   : std::string()));
}

void OpenniCamera::Close() {
  if (!impl_) return;
  if (impl_->colour.isValid()) impl_->colour.stop();
  if (impl_->depth.isValid()) impl_->depth.stop();
  if (impl_->device.isValid() && impl_->device.isFile()) {
    // OpenNI2's file player (libOniFile 2.2) has a thread that walks the stream list without its
    // lock (non-stop once a started stream is past the end of the file) and sets its run flag
    // when it starts: destroying a stream while it walks the list, or closing the device before
    // the thread has started, crashes or hangs it (seen in the tests, about one run in three).
    // With the streams stopped it looks at the list once every 10 ms; let it get there first.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (impl_->colour.isValid()) impl_->colour.destroy();
  if (impl_->depth.isValid()) impl_->depth.destroy();
  if (impl_->device.isValid()) impl_->device.close();
  if (impl_->initialised) openni::OpenNI::shutdown();
  impl_.reset();
}

CameraIntrinsics OpenniCamera::DoIntrinsics() {
  if (!is_open()) throw RuntimeFailure("camera '" + config_.device + "': not open (Open() first)");
  return impl_->K;
}

DepthFrame OpenniCamera::DoCapture() {
  const std::string where = "camera '" + config_.device + "'";
  if (!is_open()) throw RuntimeFailure(where + ": not open (Open() first)");
  Impl& m = *impl_;
  if (m.file && !config_.oni_repeat && m.num_frames > 0 && m.last_index >= m.num_frames) {
    // Stopped streams also stop OpenNI's player thread, which otherwise spins at the end.
    if (m.colour.isValid()) m.colour.stop();
    m.depth.stop();
    throw RuntimeFailure(where + ": end of the recording (" + std::to_string(m.num_frames) +
                         " frames played; camera.oni_repeat loops it)");
  }
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::microseconds(static_cast<int64_t>(std::ceil(config_.frame_timeout_s * 1e6)));
  openni::VideoStream* streams[] = {&m.depth};
  int ready = -1;
  if (openni::OpenNI::waitForAnyStream(streams, 1, &ready, RemainingMs(deadline)) !=
      openni::STATUS_OK) {
    std::ostringstream msg;
    msg << where << ": no depth frame within " << config_.frame_timeout_s << " s";
    if (m.file) {
      msg << " from the .oni (" << m.last_index << " of " << m.num_frames
          << " frames played; a recording that OpenNI2's player cannot stream, e.g. one "
             "without the cropping property, gives no frames)";
    }
    throw RuntimeFailure(OniError(msg.str()));
  }
  openni::VideoFrameRef f;
  if (m.depth.readFrame(&f) != openni::STATUS_OK || !f.isValid()) {
    throw RuntimeFailure(OniError(where + ": reading a depth frame failed"));
  }
  DepthFrame out;
  out.K = m.K;
  const int w = f.getWidth(), h = f.getHeight();
  if (w != out.K.width || h != out.K.height) {
    throw RuntimeFailure(where + ": depth frame is " + std::to_string(w) + "x" + std::to_string(h) +
                         ", the stream said " + std::to_string(out.K.width) + "x" +
                         std::to_string(out.K.height));
  }
  const openni::PixelFormat format = f.getVideoMode().getPixelFormat();
  if (format != openni::PIXEL_FORMAT_DEPTH_1_MM && format != openni::PIXEL_FORMAT_DEPTH_100_UM) {
    throw RuntimeFailure(where + ": depth frame in pixel format " +
                         std::to_string(static_cast<int>(format)) + ", not DEPTH_1_MM/100_UM");
  }
  if (f.getStrideInBytes() < static_cast<int>(sizeof(uint16_t)) * w ||
      f.getDataSize() < f.getStrideInBytes() * (h - 1) + static_cast<int>(sizeof(uint16_t)) * w) {
    throw RuntimeFailure(where + ": depth frame data is smaller than " + std::to_string(w) + "x" +
                         std::to_string(h));
  }
  out.depth_mm.resize(static_cast<size_t>(w) * h);
  const auto* base = static_cast<const uint8_t*>(f.getData());
  for (int v = 0; v < h; ++v) {
    uint16_t* row = &out.depth_mm[static_cast<size_t>(v) * w];
    std::memcpy(row, base + static_cast<size_t>(v) * f.getStrideInBytes(), sizeof(uint16_t) * w);
    if (format == openni::PIXEL_FORMAT_DEPTH_100_UM) {
      for (int u = 0; u < w; ++u) row[u] = static_cast<uint16_t>((row[u] + 5) / 10);
    }
  }
  const int64_t raw_us = static_cast<int64_t>(f.getTimestamp());
  if (m.file && m.any_frame && (raw_us <= m.last_raw_us || f.getFrameIndex() < m.last_index)) {
    // The player looped (oni_repeat): continue one frame period after the last frame.
    m.offset_us += m.last_raw_us - raw_us + m.period_us;
  }
  m.any_frame = true;
  m.last_raw_us = raw_us;
  m.last_index = f.getFrameIndex();
  out.timestamp_us = raw_us + m.offset_us;
  if (m.has_colour) {
    openni::VideoStream* cs[] = {&m.colour};
    openni::VideoFrameRef c;
    if (openni::OpenNI::waitForAnyStream(cs, 1, &ready, RemainingMs(deadline)) ==
            openni::STATUS_OK &&
        m.colour.readFrame(&c) == openni::STATUS_OK && c.isValid() && c.getWidth() == w &&
        c.getHeight() == h && c.getVideoMode().getPixelFormat() == openni::PIXEL_FORMAT_RGB888 &&
        c.getDataSize() >= c.getStrideInBytes() * (h - 1) + w * 3) {
      out.rgb.resize(static_cast<size_t>(w) * h * 3);
      const auto* cb = static_cast<const uint8_t*>(c.getData());
      for (int v = 0; v < h; ++v) {
        std::memcpy(&out.rgb[static_cast<size_t>(v) * w * 3],
                    cb + static_cast<size_t>(v) * c.getStrideInBytes(), static_cast<size_t>(w) * 3);
      }
    }
  }
  return out;
}

}  // namespace kittwin::real
