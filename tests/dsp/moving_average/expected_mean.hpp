// The rounded mean the moving average must return, derived independently of
// dsp/rounding_divide.hpp: C++ truncating division, then away from zero on a remainder of at
// least half the divisor.
#pragma once

#include <cstdint>

namespace wimu::dsp::test {

inline std::int32_t expected_rounded_mean(std::int64_t sum, std::int64_t count) {
  std::int64_t q = sum / count;
  const std::int64_t r = sum % count;
  const std::int64_t twice_abs_r = 2 * (r < 0 ? -r : r);
  if (twice_abs_r >= count) {
    q += sum < 0 ? -1 : 1;
  }
  return static_cast<std::int32_t>(q);
}

}  // namespace wimu::dsp::test
