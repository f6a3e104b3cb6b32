#include "real/real_clock.h"

#include <thread>

namespace kittwin::real {

void SteadyClock::Sleep(double seconds) {
  if (seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

double SteadyClock::Now() const { return SecondsSince(start_); }

}  // namespace kittwin::real
