// The simulator's only source of randomness. Same seed, same numbers, on every compiler and
// standard library: std::mt19937_64's output sequence is fixed by the C++ standard, but the
// std:: distributions are implementation-defined, so the uniform and normal deviates are made
// here (53-bit uniform; Marsaglia's polar method for the normal). Golden capture digests depend
// on this.
#pragma once

#include <cstdint>
#include <random>

namespace wimu::hostsim {

class DeterministicRng {
 public:
  explicit DeterministicRng(std::uint64_t seed = 1) : engine_(seed) {}

  // Independent stream for a sub-component (noise, faults, ...): the seed is mixed with the
  // stream number by SplitMix64, so streams of one run do not overlap in practice and adding
  // draws to one component does not shift another's sequence.
  [[nodiscard]] static std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

  std::uint64_t next_u64() { return engine_(); }
  // Uniform in [0, 1), 53 bits.
  double uniform();
  // Uniform in (0, 1): never 0, for logarithms.
  double uniform_open();
  // Standard normal deviate (Marsaglia polar; the second deviate of each pair is cached).
  double normal();
  // True with probability `p` (p <= 0: never, p >= 1: always; one draw either way, so the
  // sequence does not depend on p).
  bool bernoulli(double p);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace wimu::hostsim
