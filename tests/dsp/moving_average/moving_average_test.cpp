// The moving average is exact: its output equals the rounded mean of a naive sum of the last M
// inputs, for every M in 1..256, on random input spanning the whole int32 range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <random>

#include "dsp/fixed_point.hpp"
#include "dsp/moving_average.hpp"
#include "dsp/reference/moving_average_reference.hpp"
#include "dsp/rounding_divide.hpp"
#include "expected_mean.hpp"

namespace wimu::dsp {
namespace {

using test::expected_rounded_mean;

std::int32_t naive_mean(const std::deque<std::int32_t>& window) {
  std::int64_t sum = 0;
  for (std::int32_t v : window) {
    sum += v;
  }
  return expected_rounded_mean(sum, static_cast<std::int64_t>(window.size()));
}

TEST(MovingAverage, ExactAgainstNaiveSumForEveryLength) {
  std::mt19937_64 rng(20130101);
  std::uniform_int_distribution<std::int32_t> full(std::numeric_limits<std::int32_t>::min(),
                                                   std::numeric_limits<std::int32_t>::max());
  for (std::uint16_t m = 1; m <= kMaxMovingAverageLength; ++m) {
    MovingAverage average;
    ASSERT_TRUE(average.set_length(m));
    ASSERT_EQ(average.length(), m);
    std::deque<std::int32_t> window;
    const int samples = 3 * m + 50;
    for (int n = 0; n < samples; ++n) {
      const std::int32_t x = full(rng);
      if (window.empty()) {
        window.assign(m, x);  // steady state: the first sample fills the window
      } else {
        window.pop_front();
        window.push_back(x);
      }
      ASSERT_EQ(average.push(x), naive_mean(window)) << "M=" << m << " n=" << n;
    }
  }
}

TEST(MovingAverage, ExtremeInputsDoNotOverflow) {
  for (int m_int : {1, 2, 3, 4, 7, 64, 255, 256}) {
    const auto m = static_cast<std::uint16_t>(m_int);
    MovingAverage average;
    ASSERT_TRUE(average.set_length(m));
    for (int n = 0; n < 2 * m; ++n) {
      ASSERT_EQ(average.push(std::numeric_limits<std::int32_t>::max()),
                std::numeric_limits<std::int32_t>::max());
    }
    average.reset();
    for (int n = 0; n < 2 * m; ++n) {
      ASSERT_EQ(average.push(std::numeric_limits<std::int32_t>::min()),
                std::numeric_limits<std::int32_t>::min());
    }
  }
}

TEST(MovingAverage, RoundsHalvesAwayFromZero) {
  MovingAverage average;
  ASSERT_TRUE(average.set_length(2));
  average.push(0);
  EXPECT_EQ(average.push(1), 1);    // 0.5 -> 1
  average.reset();
  average.push(0);
  EXPECT_EQ(average.push(-1), -1);  // -0.5 -> -1
  ASSERT_TRUE(average.set_length(4));
  average.push(0);
  average.push(1);
  EXPECT_EQ(average.push(0), 0);    // 1/4 -> 0
  EXPECT_EQ(average.push(2), 1);    // 3/4 -> 1
  // The rounded division itself, at its documented limits.
  EXPECT_EQ(rounded_divide((std::int64_t{1} << 47) - 1, 65535),
            expected_rounded_mean((std::int64_t{1} << 47) - 1, 65535));
  EXPECT_EQ(rounded_divide(-((std::int64_t{1} << 47) - 1), 65535),
            expected_rounded_mean(-((std::int64_t{1} << 47) - 1), 65535));
  EXPECT_EQ(rounded_divide(-7, 2), -4);
  EXPECT_EQ(rounded_divide(7, 2), 4);
  EXPECT_EQ(rounded_divide(-5, 3), -2);
}

TEST(MovingAverage, StartsInSteadyState) {
  for (int m_int : {1, 4, 16, 256}) {
    const auto m = static_cast<std::uint16_t>(m_int);
    MovingAverage average;
    ASSERT_TRUE(average.set_length(m));
    EXPECT_EQ(average.push(123456789), 123456789);
    EXPECT_EQ(average.push(123456789), 123456789);
    average.reset();
    EXPECT_EQ(average.push(-5), -5);  // reset primes again
  }
}

TEST(MovingAverage, RejectsBadLengthsUnchanged) {
  MovingAverage average;
  ASSERT_TRUE(average.set_length(8));
  EXPECT_FALSE(average.set_length(0));
  EXPECT_FALSE(average.set_length(kMaxMovingAverageLength + 1));
  EXPECT_FALSE(average.set_length(65535));
  EXPECT_EQ(average.length(), 8);
}

TEST(MovingAverage, MatchesDoubleReferenceWithinHalfAnLsb) {
  // On altitudes (Q16.16 metres) the fixed-point mean differs from the double mean only by the
  // final rounding: <= 0.5 LSB (7.6 um).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (int m_int : {1, 2, 4, 8, 16, 32, 64, 128, 256, 5, 50}) {
    const auto m = static_cast<std::uint16_t>(m_int);
    MovingAverage average;
    ASSERT_TRUE(average.set_length(m));
    reference::MovingAverage ref(m);
    double worst = 0.0;
    for (int n = 0; n < 5000; ++n) {
      const double h = 9000.0 * std::sin(n * 1e-3) + noise(rng);
      const auto x = static_cast<std::int32_t>(std::lround(h * kQ16One));
      const double error = std::fabs(q16_to_double(average.push(x)) - ref.push(q16_to_double(x)));
      worst = std::max(worst, error);
    }
    EXPECT_LE(worst, 0.5 / kQ16One + 1e-9) << "M=" << m;
  }
}

}  // namespace
}  // namespace wimu::dsp
