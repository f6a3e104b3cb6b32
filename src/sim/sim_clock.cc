#include "sim/sim_clock.h"

#include <cmath>

namespace kittwin::sim {

void SimClock::Sleep(double seconds) {
  if (!(seconds > 0)) return;
  const long n = static_cast<long>(std::ceil(seconds / step_s() - 1e-9));
  for (long i = 0; i < n; ++i) Step();
}

void SimClock::Step() {
  const double t = world_.time_s();
  for (auto& c : controllers_) c(t);
  world_.Step();
}

void SimClock::AddController(std::function<void(double)> update) {
  controllers_.push_back(std::move(update));
}

}  // namespace kittwin::sim
