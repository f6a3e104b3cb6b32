#include "hw/real/openni_camera.h"

#include <OpenNI.h>

#include <cmath>
#include <cstring>

#include "common/error.h"
#include "common/log.h"

namespace kittwin::hw::real {

struct OpenniCamera::Impl {
  openni::Device device;
  openni::VideoStream depth;
  openni::VideoStream colour;
  bool initialised = false;
  bool has_colour = false;
  CameraIntrinsics K;
};

namespace {

std::string OniError(const std::string& what) {
  const char* e = openni::OpenNI::getExtendedError();
  return what + (e && *e ? std::string(": ") + e : std::string());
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
  if (impl_->depth.create(impl_->device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
    const std::string m = OniError(where + ": the device has no depth sensor");
    Close();
    throw RuntimeFailure(m);
  }
  if (!impl_->device.isFile() && !SetMode(impl_->depth, config_.width, config_.height, config_.fps,
                                          openni::PIXEL_FORMAT_DEPTH_1_MM)) {
    const std::string m = OniError(where + ": depth mode " + std::to_string(config_.width) + "x" +
                                   std::to_string(config_.height) + " at " +
                                   std::to_string(config_.fps) + " fps, 1 mm, not supported");
    Close();
    throw RuntimeFailure(m);
  }
  if (config_.colour && impl_->device.hasSensor(openni::SENSOR_COLOR) &&
      impl_->colour.create(impl_->device, openni::SENSOR_COLOR) == openni::STATUS_OK) {
    if (impl_->device.isFile() || SetMode(impl_->colour, config_.width, config_.height, config_.fps,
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
  if (impl_->device.isFile() && impl_->device.getPlaybackControl()) {
    impl_->device.getPlaybackControl()->setRepeatEnabled(config_.oni_repeat);
  }
  if (impl_->depth.start() != openni::STATUS_OK) {
    const std::string m = OniError(where + ": cannot start the depth stream");
    Close();
    throw RuntimeFailure(m);
  }
  const openni::VideoMode mode = impl_->depth.getVideoMode();
  CameraIntrinsics K;
  K.width = mode.getResolutionX();
  K.height = mode.getResolutionY();
  const double hfov = impl_->depth.getHorizontalFieldOfView();
  const double vfov = impl_->depth.getVerticalFieldOfView();
  if (!(hfov > 0 && vfov > 0)) {
    Close();
    throw RuntimeFailure(where + ": the device reports no field of view");
  }
  K.fx = K.width / (2.0 * std::tan(hfov / 2.0));
  K.fy = K.height / (2.0 * std::tan(vfov / 2.0));
  K.cx = K.width / 2.0;
  K.cy = K.height / 2.0;
  impl_->K = K;
  KITTWIN_LOG(kInfo, where << ": depth " << K.width << "x" << K.height << ", fx " << K.fx << ", fy "
                           << K.fy << (impl_->has_colour ? ", with colour" : ", depth only"));
}

void OpenniCamera::Close() {
  if (!impl_) return;
  if (impl_->colour.isValid()) {
    impl_->colour.stop();
    impl_->colour.destroy();
  }
  if (impl_->depth.isValid()) {
    impl_->depth.stop();
    impl_->depth.destroy();
  }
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
  const int timeout_ms = static_cast<int>(std::ceil(config_.frame_timeout_s * 1000));
  openni::VideoStream* streams[] = {&impl_->depth};
  int ready = -1;
  if (openni::OpenNI::waitForAnyStream(streams, 1, &ready, timeout_ms) != openni::STATUS_OK) {
    throw RuntimeFailure(OniError(where + ": no depth frame within " +
                                  std::to_string(config_.frame_timeout_s) + " s"));
  }
  openni::VideoFrameRef f;
  if (impl_->depth.readFrame(&f) != openni::STATUS_OK || !f.isValid()) {
    throw RuntimeFailure(OniError(where + ": reading a depth frame failed"));
  }
  DepthFrame out;
  out.K = impl_->K;
  const int w = f.getWidth(), h = f.getHeight();
  if (w != out.K.width || h != out.K.height) {
    throw RuntimeFailure(where + ": depth frame is " + std::to_string(w) + "x" + std::to_string(h) +
                         ", the stream said " + std::to_string(out.K.width) + "x" +
                         std::to_string(out.K.height));
  }
  out.depth_mm.resize(static_cast<size_t>(w) * h);
  const auto* base = static_cast<const uint8_t*>(f.getData());
  for (int v = 0; v < h; ++v) {
    std::memcpy(&out.depth_mm[static_cast<size_t>(v) * w], base + v * f.getStrideInBytes(),
                sizeof(uint16_t) * w);
  }
  out.timestamp_us = static_cast<int64_t>(f.getTimestamp());
  if (impl_->has_colour) {
    openni::VideoStream* cs[] = {&impl_->colour};
    openni::VideoFrameRef c;
    if (openni::OpenNI::waitForAnyStream(cs, 1, &ready, timeout_ms) == openni::STATUS_OK &&
        impl_->colour.readFrame(&c) == openni::STATUS_OK && c.isValid() && c.getWidth() == w &&
        c.getHeight() == h) {
      out.rgb.resize(static_cast<size_t>(w) * h * 3);
      const auto* cb = static_cast<const uint8_t*>(c.getData());
      for (int v = 0; v < h; ++v) {
        std::memcpy(&out.rgb[static_cast<size_t>(v) * w * 3], cb + v * c.getStrideInBytes(),
                    static_cast<size_t>(w) * 3);
      }
    }
  }
  return out;
}

}  // namespace kittwin::hw::real
