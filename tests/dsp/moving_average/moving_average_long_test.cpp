// 10^8 samples (about 23 days at 50 Hz) through an M = 256 moving average: the
// output still equals the rounded mean of a naive sum of the last M inputs, checked on every
// sample, so no drift of the running sum can go unseen.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "dsp/moving_average.hpp"
#include "expected_mean.hpp"

namespace wimu::dsp {
namespace {

constexpr std::int64_t kSamples = 100'000'000;

void run_without_drift(std::uint16_t m) {
  MovingAverage average;
  ASSERT_TRUE(average.set_length(m));
  // Our own ring and sum, recomputed from scratch every 65536 samples.
  std::int32_t ring[kMaxMovingAverageLength] = {};
  std::uint32_t state = 12345u + m;  // xorshift32: fast enough for 10^8 draws under ASan
  std::int64_t mismatches = 0;
  std::int64_t sum = 0;
  for (std::int64_t n = 0; n < kSamples; ++n) {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    // Altitude-like values (|x| < 2^30, Q16.16 metres) with full-width low bits.
    const auto x = static_cast<std::int32_t>(state >> 2) - (1 << 29);
    const auto slot = static_cast<std::size_t>(n % m);
    if (n == 0) {
      for (std::uint16_t i = 0; i < m; ++i) {
        ring[i] = x;
      }
      sum = static_cast<std::int64_t>(x) * m;
    }
    sum += static_cast<std::int64_t>(x) - ring[slot];
    ring[slot] = x;
    if ((n & 0xFFFF) == 0) {
      std::int64_t fresh = 0;
      for (std::uint16_t i = 0; i < m; ++i) {
        fresh += ring[i];
      }
      ASSERT_EQ(fresh, sum);  // the test's own bookkeeping
    }
    if (average.push(x) != test::expected_rounded_mean(sum, m)) {
      ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
  // And a constant afterwards comes out exactly.
  for (int n = 0; n < m; ++n) {
    average.push(-98765);
  }
  EXPECT_EQ(average.push(-98765), -98765);
}

TEST(MovingAverageLong, HundredMillionSamplesM256NoDrift) { run_without_drift(256); }

}  // namespace
}  // namespace wimu::dsp
