// TEST ONLY: an IterationRunner that makes deterministic synthetic attempts from (seed, iteration)
// to exercise the benchmark machinery (logs, resume, shards, merge, workers). Its numbers are not
// results of anything. Environment knobs for the worker program: KITTWIN_FAKE_BREAK=i (iteration i
// throws after two attempts), KITTWIN_FAKE_DIE=i (the process _exits after iteration i's 3rd attempt),
// KITTWIN_FAKE_ATTEMPT_MS=t (each attempt takes t ms of wall time, for the Ctrl-C tests).
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/runner.h"
#include "common/rng.h"

namespace kittwin::bench::testing {

inline std::vector<std::string> SyntheticParts() {
  return {"p1", "p2", "p3", "p4", "p5", "p6", "p7"};
}

class SyntheticRunner : public IterationRunner {
 public:
  explicit SyntheticRunner(uint64_t seed) : seed_(seed) {
    if (const char* b = std::getenv("KITTWIN_FAKE_BREAK")) break_at_ = std::atoi(b);
    if (const char* d = std::getenv("KITTWIN_FAKE_DIE")) die_at_ = std::atoi(d);
    if (const char* t = std::getenv("KITTWIN_FAKE_ATTEMPT_MS")) attempt_ms_ = std::atoi(t);
  }
  int attempt_ms_ = 0;
  int break_at_ = -1;
  int die_at_ = -1;

  IterationOutcome Run(int iteration, const std::filesystem::path& run_dir,
                       const std::filesystem::path& picture_dir, AttemptSink& sink) override {
    Rng rng = Rng::ForIteration(seed_, iteration).Derive("synthetic");
    const auto parts = SyntheticParts();
    std::vector<int> order(parts.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    for (size_t i = order.size() - 1; i > 0; --i) {
      std::swap(order[i], order[rng.UniformInt(0, static_cast<int64_t>(i))]);
    }
    IterationOutcome out;
    for (size_t k = 0; k < order.size(); ++k) {
      if (iteration == break_at_ && k == 2) throw std::runtime_error("synthetic failure");
      AttemptRecord a;
      a.part = order[k];
      a.part_name = parts[a.part];
      const double u = rng.Uniform(0, 1);
      a.match_correct = u > 0.05;
      a.hole = a.match_correct ? a.part : (a.part + 1) % 7;
      a.planner = u > 0.05 && u < 0.15 ? "no_path" : "solved";
      a.grasps = 2;
      a.slip_true_m = {rng.Normal(0, 0.002), rng.Normal(0, 0.002)};
      a.slip_measured_m = {a.slip_true_m[0] + rng.Normal(0, 5e-4),
                           a.slip_true_m[1] + rng.Normal(0, 5e-4)};
      a.position_error_m = std::abs(rng.Normal(0, 0.002));
      a.angle_error_rad = rng.Normal(0, 0.02);
      a.fully_inside = a.position_error_m < 0.003;
      if (!a.match_correct) a.cause = FailureCause::kMismatch;
      else if (a.planner != "solved") a.cause = FailureCause::kPlanner;
      else if (!a.fully_inside) a.cause = FailureCause::kPosition;
      else a.cause = FailureCause::kNone;
      a.sim_s = 20.0 + rng.Uniform(0, 5);
      a.wall_s = 0.001;  // a wall time that differs from run to run would be fine too
      out.sim_s += a.sim_s;
      if (attempt_ms_ > 0) ::usleep(static_cast<useconds_t>(attempt_ms_) * 1000);
      sink.Record(a);
      if (iteration == die_at_ && k == 2) ::_exit(9);  // as a kill would: no clean-up at all
    }
    if (!picture_dir.empty()) {
      std::filesystem::create_directories(run_dir / picture_dir);
      const auto rel = picture_dir / "overview.png";
      std::ofstream(run_dir / rel) << "not really a png";
      out.pictures.push_back(rel.string());
    }
    out.timing_s = {{"physics", 0.5}, {"render", 0.25}};
    return out;
  }

 private:
  uint64_t seed_;
};

}  // namespace kittwin::bench::testing
