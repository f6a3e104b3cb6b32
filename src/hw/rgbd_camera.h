// The depth camera as the task and vision see it, sim, real or replayed: one call gives the
// next depth + colour frame (uint16 mm, 0 = no data) with the device's intrinsics. The camera
// does not know where it is: the caller poses the frame from the arm state and hand-eye transform.
#pragma once

#include "common/depth_frame.h"

namespace kittwin::hw {

class RgbdCamera {
 public:
  virtual ~RgbdCamera() = default;
  CameraIntrinsics Intrinsics() { return DoIntrinsics(); }
  /// Blocks until the next frame; throws RuntimeFailure if the device is gone.
  DepthFrame Capture() { return DoCapture(); }

 protected:
  virtual CameraIntrinsics DoIntrinsics() = 0;
  virtual DepthFrame DoCapture() = 0;
};

/// Time as the task sees it. In the twin, Sleep advances the simulation; on the real cell it
/// sleeps. The task never reads the wall clock for a decision.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual void Sleep(double seconds) = 0;
  virtual double Now() const = 0;  // seconds since the backend started
};

}  // namespace kittwin::hw
