// hw::Clock for the real cell: a monotonic clock (steady_clock) that really sleeps. Now() is
// seconds since construction. Used only on real hardware; the twin's clock is simulated time.
#pragma once

#include <chrono>

#include "common/elapsed.h"
#include "hw/rgbd_camera.h"

namespace kittwin::real {

class SteadyClock : public hw::Clock {
 public:
  SteadyClock() : start_(std::chrono::steady_clock::now()) {}
  void Sleep(double seconds) override;
  double Now() const override;

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace kittwin::real
