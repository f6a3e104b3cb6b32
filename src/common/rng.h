// Seeded random numbers. One Rng per benchmark iteration, derived from (seed, iteration) alone,
// and passed down; sub-streams are derived by name so that adding a draw in one stage does not
// shift the numbers of another. Same seed + same build = same numbers on any machine.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace kittwin {

class Rng {
 public:
  explicit Rng(uint64_t seed);

  /// The stream of iteration `index` of a run seeded with `seed`.
  static Rng ForIteration(uint64_t seed, uint64_t index);

  /// An independent stream named `name` (e.g. "layout", "sensor", "planner").
  Rng Derive(std::string_view name) const;

  uint64_t seed() const { return seed_; }

  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi);
  /// Standard normal scaled: N(mean, sigma^2).
  double Normal(double mean, double sigma);
  /// Uniform integer in [lo, hi].
  int64_t UniformInt(int64_t lo, int64_t hi);
  /// Next raw 64-bit value.
  uint64_t Next();

  std::mt19937_64& engine() { return engine_; }

 private:
  uint64_t seed_;
  std::mt19937_64 engine_;
};

/// SplitMix64 mixing of a value: used to derive seeds.
uint64_t MixSeed(uint64_t x);

}  // namespace kittwin
