// OpenniCamera without a device: every failure is a clear RuntimeFailure, never a crash or a hang;
// and .oni playback for real, through OpenNI2's own file driver (libOniFile) on recordings that
// the test writes into a temporary folder.
//
// Why the test writes its .oni itself: OpenNI2's player (2.2) drops every frame of a stream whose
// recording has no "xnCropping" property, and OpenNI's Recorder writes that property only when
// the recorded stream supports cropping. The Dummy device (the one device available without
// hardware) does not, so what it records opens but never plays. WriteOni below writes the record
// layout the player reads (file format 1.0.1.0, uncompressed depth) with that property; one test
// then re-records such a file with openni::Recorder (16z compression, as a real recording) and
// plays that, and one shows that a file without the property fails within frame_timeout_s.
// (Recording from the Dummy device in the test was tried: OpenNI's Recorder with it crashed in
// libOpenNI2 in 2 of about 20 runs, so the test imitates that file instead.)
#include <OniCAPI.h>
#include <OpenNI.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "common/error.h"
#include "real/openni_camera.h"

namespace kittwin::real {
namespace {

namespace fs = std::filesystem;

TEST(OpenniCameraTest, NoDeviceGivesAClearError) {
  OpenniConfig c;
  c.device = "any";
  OpenniCamera cam(c);
  try {
    cam.Open();
    GTEST_SKIP() << "an OpenNI2 device is attached; this test expects none";
  } catch (const RuntimeFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("camera 'any'"), std::string::npos) << m;
  }
  EXPECT_FALSE(cam.is_open());
  EXPECT_THROW(cam.Capture(), RuntimeFailure);
  EXPECT_THROW(cam.Intrinsics(), RuntimeFailure);
}

TEST(OpenniCameraTest, MissingOniFileGivesAClearError) {
  OpenniConfig c;
  c.device = "/nonexistent/recording.oni";
  OpenniCamera cam(c);
  try {
    cam.Open();
    FAIL();
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/recording.oni"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(cam.is_open());
}

// --- .oni recordings -------------------------------------------------------------------------

// OpenNI2 loads its drivers from OpenNI2/Drivers beside libOpenNI2.
bool HaveOpenniDriver(const std::string& file) {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&oniInitialize), &info) == 0 || !info.dli_fname) return false;
  return fs::exists(fs::path(info.dli_fname).parent_path() / "OpenNI2" / "Drivers" / file);
}

#define REQUIRE_ONI_PLAYER()                                                         \
  do {                                                                               \
    if (!HaveOpenniDriver("libOniFile.so")) {                                        \
      GTEST_SKIP() << "OpenNI2's file driver libOniFile.so is not installed beside " \
                      "libOpenNI2 (Debian: libopenni2-0)";                           \
    }                                                                                \
  } while (0)

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "kittwin_oni_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

constexpr int kW = 320, kH = 240, kFps = 30, kFrames = 10;
constexpr int64_t kPeriodUs = 1000000 / kFps;

// Frame k's depth in mm: a ramp that differs in every pixel and frame, with holes (0).
uint16_t DepthMm(int u, int v, int k) {
  if ((u + 2 * v + 3 * k) % 23 == 0) return 0;
  return static_cast<uint16_t>(400 + (u * 7 + v * 3 + k * 97) % 3000);
}

std::vector<uint16_t> FrameMm(int k) {
  std::vector<uint16_t> d(static_cast<size_t>(kW) * kH);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) d[static_cast<size_t>(v) * kW + u] = DepthMm(u, v, k);
  return d;
}

// Which frame this is (-1 = none of them).
int FrameOf(const std::vector<uint16_t>& depth) {
  for (int k = 0; k < kFrames; ++k)
    if (depth == FrameMm(k)) return k;
  return -1;
}

struct OniSpec {
  bool fov = true;  // write the field of view (radians)
  double hfov_rad = 1.0, vfov_rad = 0.75;
  bool depth_100um = false;  // DEPTH_100_UM instead of DEPTH_1_MM
  bool cropping = true;      // write the cropping property (without it no frame plays)
};

// A depth-only .oni of kFrames frames (frame k at k * kPeriodUs), in the record layout OpenNI2's
// file driver reads: a file header, then records of a 28-byte header (magic "NIR\0", type, node
// id, size of header + fields, payload size, 64-bit undo position) and their fields; strings are
// a uint32 length (with the NUL) and the characters. Node 1 is the depth stream.
class OniWriter {
 public:
  explicit OniWriter(const OniSpec& spec) {
    const uint64_t max_ts = (kFrames - 1) * kPeriodUs;
    Bytes("NI10", 4);
    Put<uint8_t>(1), Put<uint8_t>(0), Put<uint16_t>(1), Put<uint32_t>(0);  // version 1.0.1.0
    Put<uint64_t>(max_ts);
    Put<uint32_t>(1);  // largest node id
    const size_t node_added = Begin(kNodeAdded);
    Str("Depth");
    Put<uint32_t>(2);                                       // depth generator
    Put<uint32_t>('N' | 'O' << 8 | 'N' << 16 | 'E' << 24);  // uncompressed
    Put<uint32_t>(kFrames), Put<uint64_t>(0), Put<uint64_t>(max_ts);
    Put<uint64_t>(0);  // no seek table
    End(node_added);
    IntProp("oniRequiredFrameSize", kW * kH * 2);
    IntProp("xnIsGenerating", 1);
    IntProp("xnDeviceMaxDepth", 10000);
    const uint32_t mode[3] = {kW, kH, kFps};
    GeneralProp("xnMapOutputMode", mode, sizeof(mode));
    IntProp("oniPixelFormat",
            spec.depth_100um ? openni::PIXEL_FORMAT_DEPTH_100_UM : openni::PIXEL_FORMAT_DEPTH_1_MM);
    if (spec.fov) {
      const double fov[2] = {spec.hfov_rad, spec.vfov_rad};
      GeneralProp("xnFOV", fov, sizeof(fov));
    }
    if (spec.cropping) {  // off: int enabled, uint16 x, y, width, height
      std::vector<uint8_t> crop(12, 0);
      const uint16_t wh[2] = {kW, kH};
      std::memcpy(&crop[8], wh, sizeof(wh));
      GeneralProp("xnCropping", crop.data(), crop.size());
    }
    End(Begin(kStateReady));
    const size_t data_begin = Begin(kDataBegin);
    Put<uint32_t>(kFrames), Put<uint64_t>(max_ts);
    End(data_begin);
    uint64_t previous = 0;
    for (int k = 0; k < kFrames; ++k) {
      const size_t at = Begin(kNewData, 1, previous);
      previous = at;
      Put<uint64_t>(k * kPeriodUs);
      Put<uint32_t>(k + 1);  // frame numbers start at 1
      std::vector<uint16_t> d = FrameMm(k);
      if (spec.depth_100um)
        for (auto& x : d) x = static_cast<uint16_t>(x * 10);
      Bytes(d.data(), d.size() * sizeof(uint16_t));
      End(at, d.size() * sizeof(uint16_t));
    }
    End(Begin(kNodeRemoved, 1, node_added));
    End(Begin(kEnd, 0));
  }

  void Save(const std::string& path) const {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(b_.data()), static_cast<std::streamsize>(b_.size()));
    if (!f) throw std::runtime_error("cannot write " + path);
  }

 private:
  enum : uint32_t {
    kIntProp = 3,
    kGeneralProp = 6,
    kNodeRemoved = 7,
    kDataBegin = 8,
    kStateReady = 9,
    kNewData = 10,
    kEnd = 11,
    kNodeAdded = 13
  };

  template <class T>
  void Put(T v) {
    Bytes(&v, sizeof(v));
  }
  void Bytes(const void* p, size_t n) {
    const auto* c = static_cast<const uint8_t*>(p);
    b_.insert(b_.end(), c, c + n);
  }
  void Str(const std::string& s) {
    Put<uint32_t>(static_cast<uint32_t>(s.size() + 1));
    Bytes(s.c_str(), s.size() + 1);
  }
  size_t Begin(uint32_t type, uint32_t node = 1, uint64_t undo = 0) {
    const size_t at = b_.size();
    Put<uint32_t>(0x0052494E), Put<uint32_t>(type), Put<uint32_t>(node);
    Put<uint32_t>(0), Put<uint32_t>(0);  // sizes, set by End
    Put<uint64_t>(undo);
    return at;
  }
  void End(size_t at, size_t payload = 0) {
    const auto fields = static_cast<uint32_t>(b_.size() - at - payload);
    const auto p = static_cast<uint32_t>(payload);
    std::memcpy(&b_[at + 12], &fields, 4);
    std::memcpy(&b_[at + 16], &p, 4);
  }
  void IntProp(const std::string& name, uint64_t value) {
    const size_t at = Begin(kIntProp);
    Str(name);
    Put<uint32_t>(8), Put<uint64_t>(value);
    End(at);
  }
  void GeneralProp(const std::string& name, const void* data, size_t n) {
    const size_t at = Begin(kGeneralProp);
    Str(name);
    Put<uint32_t>(static_cast<uint32_t>(n));
    Bytes(data, n);
    End(at);
  }

  std::vector<uint8_t> b_;
};

std::string WriteOni(const TempDir& dir, const std::string& name, const OniSpec& spec = {}) {
  const std::string path = dir.File(name);
  OniWriter(spec).Save(path);
  return path;
}

OpenniConfig FileConfig(const std::string& path, bool repeat) {
  OpenniConfig c;
  c.device = path;
  c.width = 640;  // ignored for files: the recording's mode counts
  c.height = 480;
  c.oni_repeat = repeat;
  c.frame_timeout_s = 1.0;
  return c;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

TEST(OpenniCameraOniTest, PlaysARecordingFrameByFrameAndEndsWithAClearError) {
  REQUIRE_ONI_PLAYER();
  TempDir dir;
  OpenniCamera cam(FileConfig(WriteOni(dir, "cell.oni"), /*repeat=*/false));
  cam.Open();
  ASSERT_TRUE(cam.is_open());
  EXPECT_TRUE(cam.is_file());
  const CameraIntrinsics K = cam.Intrinsics();
  EXPECT_EQ(K.width, kW);
  EXPECT_EQ(K.height, kH);
  EXPECT_NEAR(K.fx, kW / (2 * std::tan(0.5)), 1e-3);  // hfov 1.0 rad as recorded
  EXPECT_NEAR(K.fy, kH / (2 * std::tan(0.375)), 1e-3);
  EXPECT_DOUBLE_EQ(K.cx, kW / 2.0);
  EXPECT_DOUBLE_EQ(K.cy, kH / 2.0);

  // Played at the recorded speed; a busy machine may make OpenNI skip a frame, never reorder.
  std::vector<int> seen;
  int64_t last_ts = -1;
  std::string end_error;
  double end_wait_s = 0;
  for (int i = 0; i < 3 * kFrames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const DepthFrame f = cam.Capture();
      ASSERT_EQ(f.K.width, kW);
      ASSERT_EQ(f.K.height, kH);
      ASSERT_EQ(f.depth_mm.size(), static_cast<size_t>(kW) * kH);
      EXPECT_GT(f.timestamp_us, last_ts);
      last_ts = f.timestamp_us;
      const int k = FrameOf(f.depth_mm);
      ASSERT_GE(k, 0) << "frame " << i << " is none of the recorded frames";
      EXPECT_EQ(f.timestamp_us, k * kPeriodUs) << "frame " << k << " has the recorded time";
      EXPECT_TRUE(f.rgb.empty());  // depth-only recording
      seen.push_back(k);
    } catch (const RuntimeFailure& e) {
      end_error = e.what();
      end_wait_s = Seconds(t0);
      break;
    }
  }
  ASSERT_FALSE(seen.empty());
  EXPECT_LE(seen.front(), 2) << "playback starts at the start";
  EXPECT_EQ(seen.back(), kFrames - 1);
  EXPECT_GE(seen.size(), static_cast<size_t>(kFrames / 2)) << "most frames arrive";
  EXPECT_NE(end_error.find("end of the recording"), std::string::npos) << end_error;
  EXPECT_NE(end_error.find("10 frames"), std::string::npos) << end_error;
  EXPECT_LT(end_wait_s, 0.2) << "the end is reported at once, not after frame_timeout_s";
  EXPECT_THROW(cam.Capture(), RuntimeFailure);  // and stays reported
  cam.Close();
  EXPECT_FALSE(cam.is_open());
}

TEST(OpenniCameraOniTest, RepeatLoopsWithIncreasingTimestamps) {
  REQUIRE_ONI_PLAYER();
  TempDir dir;
  OpenniCamera cam(FileConfig(WriteOni(dir, "cell.oni"), /*repeat=*/true));
  cam.Open();
  int64_t last_ts = -1;
  int last_k = -1, loops = 0;
  for (int i = 0; i < 2 * kFrames + 5; ++i) {
    const DepthFrame f = cam.Capture();  // never the end
    const int k = FrameOf(f.depth_mm);
    ASSERT_GE(k, 0) << "capture " << i;
    EXPECT_GT(f.timestamp_us, last_ts) << "capture " << i;
    // Within a loop the spacing is the recorded one; across loops one frame period or more.
    if (last_k >= 0 && k > last_k) {
      EXPECT_EQ(f.timestamp_us - last_ts, (k - last_k) * kPeriodUs);
    }
    if (k < last_k) {
      ++loops;
      EXPECT_GE(f.timestamp_us - last_ts, kPeriodUs);
    }
    last_ts = f.timestamp_us;
    last_k = k;
  }
  EXPECT_GE(loops, 2);
}

TEST(OpenniCameraOniTest, ARecordingWithoutFieldOfViewNeedsFovDeg) {
  REQUIRE_ONI_PLAYER();
  TempDir dir;
  OniSpec spec;
  spec.fov = false;
  const std::string path = WriteOni(dir, "nofov.oni", spec);
  {
    OpenniCamera cam(FileConfig(path, false));
    try {
      cam.Open();
      FAIL() << "opened without a field of view";
    } catch (const RuntimeFailure& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("reports no field of view"), std::string::npos) << m;
      EXPECT_NE(m.find("camera.fov_deg is not set"), std::string::npos) << m;
    }
    EXPECT_FALSE(cam.is_open());
  }
  OpenniConfig c = FileConfig(path, false);
  c.fov_deg = {57.5, 45.0};
  OpenniCamera cam(c);
  cam.Open();
  const CameraIntrinsics K = cam.Intrinsics();
  EXPECT_NEAR(K.fx, kW / (2 * std::tan(57.5 / 2 * M_PI / 180)), 1e-9);
  EXPECT_NEAR(K.fy, kH / (2 * std::tan(45.0 / 2 * M_PI / 180)), 1e-9);
  EXPECT_EQ(FrameOf(cam.Capture().depth_mm), 0);

  // fov_deg is a fallback only: a recorded field of view wins.
  c.device = WriteOni(dir, "fov.oni");
  OpenniCamera with_fov(c);
  with_fov.Open();
  EXPECT_NEAR(with_fov.Intrinsics().fx, kW / (2 * std::tan(0.5)), 1e-3);
}

TEST(OpenniCameraOniTest, DepthIn100MicrometreUnitsComesOutInMm) {
  REQUIRE_ONI_PLAYER();
  TempDir dir;
  OniSpec spec;
  spec.depth_100um = true;
  OpenniCamera cam(FileConfig(WriteOni(dir, "um.oni", spec), false));
  cam.Open();
  EXPECT_EQ(FrameOf(cam.Capture().depth_mm), 0);
}

// An OpenNI2 context of the test's own, outside OpenniCamera.
struct OpenniContext {
  OpenniContext() { ok = openni::OpenNI::initialize() == openni::STATUS_OK; }
  ~OpenniContext() {
    if (ok) openni::OpenNI::shutdown();
  }
  bool ok = false;
};

// Stops, then destroys, as OpenniCamera::Close() does: OpenNI's file player thread must see the
// stop before the stream and the device go, or it may crash.
void StopAndClose(openni::VideoStream& stream, openni::Device& device) {
  stream.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  stream.destroy();
  device.close();
}

TEST(OpenniCameraOniTest, PlaysWhatOpenNIsRecorderWrote) {
  REQUIRE_ONI_PLAYER();
  TempDir dir;
  const std::string source = WriteOni(dir, "source.oni");
  const std::string recorded = dir.File("recorded.oni");
  std::vector<std::vector<uint16_t>> read_while_recording;
  {
    OpenniContext context;
    ASSERT_TRUE(context.ok) << openni::OpenNI::getExtendedError();
    openni::Device device;
    ASSERT_EQ(device.open(source.c_str()), openni::STATUS_OK) << openni::OpenNI::getExtendedError();
    device.getPlaybackControl()->setRepeatEnabled(false);
    openni::VideoStream depth;
    ASSERT_EQ(depth.create(device, openni::SENSOR_DEPTH), openni::STATUS_OK);
    openni::Recorder recorder;
    ASSERT_EQ(recorder.create(recorded.c_str()), openni::STATUS_OK);
    ASSERT_EQ(recorder.attach(depth, /*allowLossyCompression=*/false), openni::STATUS_OK);
    ASSERT_EQ(depth.start(), openni::STATUS_OK);
    ASSERT_EQ(recorder.start(), openni::STATUS_OK);
    openni::VideoStream* streams[] = {&depth};
    int ready = -1, last_index = 0;
    while (last_index < kFrames &&
           openni::OpenNI::waitForAnyStream(streams, 1, &ready, 2000) == openni::STATUS_OK) {
      openni::VideoFrameRef f;
      ASSERT_EQ(depth.readFrame(&f), openni::STATUS_OK);
      const auto* d = static_cast<const uint16_t*>(f.getData());
      read_while_recording.emplace_back(d, d + kW * kH);
      last_index = f.getFrameIndex();
    }
    recorder.stop();
    recorder.destroy();
    StopAndClose(depth, device);
  }
  ASSERT_FALSE(read_while_recording.empty());
  EXPECT_EQ(FrameOf(read_while_recording.back()), kFrames - 1);

  OpenniCamera cam(FileConfig(recorded, false));
  cam.Open();
  EXPECT_TRUE(cam.is_file());
  EXPECT_EQ(cam.Intrinsics().width, kW);
  EXPECT_NEAR(cam.Intrinsics().fx, kW / (2 * std::tan(0.5)), 1e-3);  // the Recorder kept the FOV
  int64_t last_ts = -1;
  std::vector<uint16_t> last;
  try {
    for (int i = 0; i < 3 * kFrames; ++i) {
      const DepthFrame f = cam.Capture();
      EXPECT_GT(f.timestamp_us, last_ts);
      last_ts = f.timestamp_us;
      EXPECT_GE(FrameOf(f.depth_mm), 0) << "played frame " << i << " was never recorded";
      last = f.depth_mm;
    }
    FAIL() << "the recording did not end";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("end of the recording"), std::string::npos) << e.what();
  }
  EXPECT_EQ(last, read_while_recording.back());
}

// A recording without the cropping property, as openni::Recorder makes from the Dummy device,
// opens but plays no frame (see the top): Capture() must fail within frame_timeout_s, not hang.
TEST(OpenniCameraOniTest, ARecordingThePlayerCannotStreamFailsWithinTheFrameTimeout) {
  REQUIRE_ONI_PLAYER();
  TempDir dir;
  OniSpec spec;
  spec.cropping = false;
  OpenniConfig c = FileConfig(WriteOni(dir, "nocrop.oni", spec), false);
  c.frame_timeout_s = 0.3;
  OpenniCamera cam(c);
  cam.Open();
  EXPECT_TRUE(cam.is_file());
  EXPECT_EQ(cam.Intrinsics().width, kW);
  for (int i = 0; i < 2; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      cam.Capture();
      FAIL() << "a recording without cropping played; OpenNI2's player has changed, revisit the "
                "notes at the top";
    } catch (const RuntimeFailure& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("no depth frame within 0.3 s from the .oni (0 of 10 frames played"),
                std::string::npos)
          << m;
    }
    const double waited = Seconds(t0);
    EXPECT_GE(waited, 0.25);
    EXPECT_LT(waited, 1.5);
  }
}

}  // namespace
}  // namespace kittwin::real
