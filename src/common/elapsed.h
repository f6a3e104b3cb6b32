// Wall time since a steady-clock instant, in seconds (timeouts, wall times of runs and attempts).
#pragma once

#include <chrono>

namespace kittwin {

inline double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace kittwin
