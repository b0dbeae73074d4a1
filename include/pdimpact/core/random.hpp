#pragma once
// Counter-based random numbers: a draw is a pure function of (seed, stream, index), so a
// scattered strength or a shot's perturbation is the same on any number of threads and ranks
// and on any standard library (std:: distributions are not portable across implementations).
// Host code (set-up).
#include <cmath>
#include <cstdint>

namespace pdimpact::random {

/// SplitMix64's finaliser: a bijective 64-bit mix with full avalanche.
inline std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

inline std::uint64_t key(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return mix(mix(mix(seed) ^ stream) ^ index);
}

/// Uniform in (0, 1), never 0 (so that its logarithm is finite).
inline double uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return (static_cast<double>(key(seed, stream, index) >> 11) + 0.5) * 0x1.0p-53;
}

/// Standard normal (Box-Muller on two uniforms of the same draw).
inline double normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const double u1 = uniform(seed, stream, 2 * index);
  const double u2 = uniform(seed, stream, 2 * index + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// Log-normal factor of mean 1 and coefficient of variation `cov` for draw `z` ~ N(0, 1).
inline double unit_mean_lognormal(double z, double cov) {
  const double s2 = std::log(1.0 + cov * cov);
  return std::exp(std::sqrt(s2) * z - 0.5 * s2);
}

}  // namespace pdimpact::random
