// The random numbers of sweeps, defined here bit for bit so that a run's draws depend on nothing
// but its seed: not on the standard library (std:: distributions differ between
// implementations), the job count or the order runs finish in.
//   generator: SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
//              generators", OOPSLA 2014), a 64-bit counter through a bijective mixer;
//   uniform:   the top 53 bits as k / 2^53 in [0, 1);
//   normal:    Box-Muller from two uniforms;
//   log-uniform: exp of a uniform between log(low) and log(high).
#pragma once

#include <cstdint>
#include <string_view>

namespace ctrlbench {

/// SplitMix64's finaliser: a bijection of 64-bit words with good avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// FNV-1a of a string: the per-axis part of a stream's seed.
constexpr std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// The seed of sample `index` of a sweep with master seed `master`.
constexpr std::uint64_t sample_seed(std::uint64_t master, std::uint64_t index) {
  return mix64(mix64(master) ^ index);
}

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : state_(seed) {}

  /// The stream of one axis of one sample: adding or reordering axes leaves the others' draws.
  static RandomStream for_axis(std::uint64_t sample, std::string_view axis) {
    return RandomStream(mix64(sample ^ fnv1a64(axis)));
  }

  /// SplitMix64: the state advances by the golden gamma and is mixed (mix64 adds the gamma).
  std::uint64_t next() {
    const std::uint64_t z = state_;
    state_ += 0x9e3779b97f4a7c15ULL;
    return mix64(z);
  }

  /// In [0, 1), a multiple of 2^-53.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  double uniform(double low, double high) { return low + (high - low) * uniform01(); }

  double normal(double mean, double deviation);

  double log_uniform(double low, double high);

  /// An integer seed in [0, 2^31 - 1], for components that take one.
  std::int64_t seed31() { return static_cast<std::int64_t>(next() >> 33); }

 private:
  std::uint64_t state_;
};

}  // namespace ctrlbench
