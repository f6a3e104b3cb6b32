// Simulated time: Sleep(s) advances the physics world by whole steps, and before every step runs
// the controllers registered with it (the simulated arm and gripper servo loops), so the arm
// keeps tracking and the gripper keeps squeezing whoever is waiting. Seconds of simulated time.
#pragma once

#include <functional>
#include <vector>

#include "hw/rgbd_camera.h"
#include "physics/world.h"

namespace kittwin::sim {

class SimClock : public hw::Clock {
 public:
  explicit SimClock(physics::World& world) : world_(world) {}

  /// Advances by whole physics steps until at least `seconds` more simulated time has passed.
  void Sleep(double seconds) override;
  /// Simulated seconds since the world was built.
  double Now() const override { return world_.time_s(); }

  /// One physics step: every controller's update (in registration order), then World::Step().
  void Step();
  /// Registers `update(t)`, called with the time of the step about to be taken.
  void AddController(std::function<void(double t)> update);

  double step_s() const { return world_.options().step_s; }
  physics::World& world() { return world_; }

 private:
  physics::World& world_;
  std::vector<std::function<void(double)>> controllers_;
};

}  // namespace kittwin::sim
