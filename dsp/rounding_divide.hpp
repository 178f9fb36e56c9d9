// Exact rounded division of a 64-bit sum by a small count, without a 64-bit division (which
// is a library call on the Cortex-M3): two 32-bit divisions (UDIV) by long division in base
// 2^16. Used by the moving average (every sample) and the bias capture (once per capture).
#pragma once

#include <cstdint>

namespace wimu::dsp {

// round(sum / count), ties away from zero, exact. Requires 1 <= count <= 65535 and
// |sum| < 2^47 (any sum of up to 65535 int32 values is). The result fits int32 when the sum is
// one of at most `count` int32 values.
inline std::int32_t rounded_divide(std::int64_t sum, std::uint32_t count) {
  const bool negative = sum < 0;
  // |sum| + floor(count/2): floor((n + count/2) / count) rounds to nearest, halves up.
  const std::uint64_t n =
      (negative ? static_cast<std::uint64_t>(-sum) : static_cast<std::uint64_t>(sum)) + (count >> 1);
  const auto high = static_cast<std::uint32_t>(n >> 16);  // < 2^32 as n < 2^48
  // count >= 1 is a precondition every caller enforces (MovingAverage::set_length,
  // BiasCapture::set_samples); a check here would cost every sample.
  const std::uint32_t q_high = high / count;  // NOLINT(clang-analyzer-core.DivideZero)
  const std::uint32_t r_high = high - q_high * count;      // < count <= 2^16
  const std::uint32_t low = (r_high << 16) | static_cast<std::uint32_t>(n & 0xFFFFu);
  const std::uint32_t q_low = low / count;
  const std::uint64_t q = (static_cast<std::uint64_t>(q_high) << 16) + q_low;
  return negative ? static_cast<std::int32_t>(-static_cast<std::int64_t>(q))
                  : static_cast<std::int32_t>(q);
}

}  // namespace wimu::dsp
