#include "common/rng.h"

#include <cmath>

namespace kittwin {

uint64_t MixSeed(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Rng::Rng(uint64_t seed) : seed_(seed), engine_(MixSeed(seed)) {}

Rng Rng::ForIteration(uint64_t seed, uint64_t index) {
  return Rng(MixSeed(seed) ^ MixSeed(index + 0x632be59bd9b4e019ULL));
}

Rng Rng::Derive(std::string_view name) const {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a over the name
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return Rng(MixSeed(seed_ ^ MixSeed(h)));
}

// The distributions are written out here rather than taken from <random>, whose algorithms are
// implementation-defined, so a results file does not change with the standard library.
uint64_t Rng::Next() { return engine_(); }

double Rng::Uniform(double lo, double hi) {
  const double u = static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

double Rng::Normal(double mean, double sigma) {
  // Box-Muller, one value per call (no cached second value: keeps streams simple to reason about).
  double u1 = Uniform(0.0, 1.0);
  if (u1 < 1e-300) u1 = 1e-300;
  const double u2 = Uniform(0.0, 1.0);
  return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

int64_t Rng::UniformInt(int64_t lo, int64_t hi) {
  const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
  if (span == 0) return static_cast<int64_t>(engine_());
  return lo + static_cast<int64_t>(engine_() % span);
}

}  // namespace kittwin
