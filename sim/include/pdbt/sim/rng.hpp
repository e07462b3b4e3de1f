#pragma once
// A small, portable, seeded random number generator (SplitMix64). std:: distributions differ
// between standard libraries; these draws are bit-identical everywhere, so a seed names a run.
#include <cstdint>

namespace pdbt::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  /// An independent stream for one purpose (placement, detection, ...), derived from a seed.
  static Rng stream(std::uint64_t seed, std::uint64_t purpose) {
    Rng r(seed ^ (purpose * 0x9E3779B97F4A7C15ull));
    r.next();
    return r;
  }

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }

 private:
  std::uint64_t state_;
};

}  // namespace pdbt::sim
