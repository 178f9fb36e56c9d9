// Bias capture: the rounded mean of the first N inputs, not valid before; relative = x - bias.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "dsp/bias_capture.hpp"
#include "dsp/fixed_point.hpp"
#include "dsp/reference/bias_capture_reference.hpp"

namespace wimu::dsp {
namespace {

// Independent rounding: truncating division, then away from zero on |remainder| >= N/2.
std::int32_t expected_mean(std::int64_t sum, std::int64_t n) {
  std::int64_t q = sum / n;
  const std::int64_t r = sum % n;
  if (2 * (r < 0 ? -r : r) >= n) {
    q += sum < 0 ? -1 : 1;
  }
  return static_cast<std::int32_t>(q);
}

TEST(BiasCapture, MeanOfTheFirstFiftySamples) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::int32_t> dist(-(1 << 30), 1 << 30);
  BiasCapture bias;
  std::int64_t sum = 0;
  std::vector<std::int32_t> inputs;
  for (int n = 0; n < BiasCapture::kDefaultSamples; ++n) {
    const std::int32_t x = dist(rng);
    inputs.push_back(x);
    sum += x;
    const std::int32_t relative = bias.push(x);
    if (n + 1 < BiasCapture::kDefaultSamples) {
      EXPECT_FALSE(bias.valid()) << n;
      EXPECT_EQ(relative, 0) << n;
    } else {
      ASSERT_TRUE(bias.valid());
      EXPECT_EQ(bias.bias_q16_m(), expected_mean(sum, BiasCapture::kDefaultSamples));
      EXPECT_EQ(relative, x - bias.bias_q16_m());  // the completing sample is already relative
    }
  }
  const std::int32_t b = bias.bias_q16_m();
  for (std::int32_t x : inputs) {
    EXPECT_EQ(bias.push(x), x - b);  // the bias stays fixed
  }
}

TEST(BiasCapture, RoundsHalvesAwayFromZero) {
  BiasCapture bias;
  ASSERT_TRUE(bias.set_samples(2));
  bias.push(0);
  bias.push(-3);  // -1.5 -> -2
  EXPECT_EQ(bias.bias_q16_m(), -2);
  ASSERT_TRUE(bias.set_samples(2));
  bias.push(0);
  bias.push(3);  // 1.5 -> 2
  EXPECT_EQ(bias.bias_q16_m(), 2);
}

TEST(BiasCapture, RestartAndSetSamples) {
  BiasCapture bias;
  ASSERT_TRUE(bias.set_samples(3));
  bias.push(10);
  bias.push(20);
  bias.push(30);
  ASSERT_TRUE(bias.valid());
  EXPECT_EQ(bias.bias_q16_m(), 20);
  bias.restart();
  EXPECT_FALSE(bias.valid());
  EXPECT_EQ(bias.push(100), 0);
  EXPECT_EQ(bias.push(100), 0);
  EXPECT_EQ(bias.push(100), 0);  // 3rd: bias 100, relative 0
  EXPECT_TRUE(bias.valid());
  EXPECT_EQ(bias.push(150), 50);
  EXPECT_FALSE(bias.set_samples(0));
  EXPECT_TRUE(bias.valid());  // unchanged by a refused setting
  ASSERT_TRUE(bias.set_samples(1));
  EXPECT_EQ(bias.push(7), 0);
  EXPECT_TRUE(bias.valid());
  EXPECT_EQ(bias.push(9), 2);
}

TEST(BiasCapture, LongestCaptureAndExtremesDoNotOverflow) {
  BiasCapture bias;
  ASSERT_TRUE(bias.set_samples(65535));
  for (int n = 0; n < 65535; ++n) {
    bias.push(std::numeric_limits<std::int32_t>::max());
  }
  ASSERT_TRUE(bias.valid());
  EXPECT_EQ(bias.bias_q16_m(), std::numeric_limits<std::int32_t>::max());
  // A difference beyond int32 saturates instead of wrapping to a plausible value.
  EXPECT_EQ(bias.push(std::numeric_limits<std::int32_t>::min()),
            std::numeric_limits<std::int32_t>::min());
  ASSERT_TRUE(bias.set_samples(1));
  bias.push(std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(bias.push(std::numeric_limits<std::int32_t>::max()),
            std::numeric_limits<std::int32_t>::max());
}

TEST(BiasCapture, MatchesDoubleReferenceWithinHalfAnLsb) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(120.0, 0.4);
  BiasCapture bias;
  reference::BiasCapture ref(BiasCapture::kDefaultSamples);
  for (int n = 0; n < 500; ++n) {
    const auto x = static_cast<std::int32_t>(std::lround(noise(rng) * kQ16One));
    const double out = q16_to_double(bias.push(x));
    const double expected = ref.push(q16_to_double(x));
    ASSERT_EQ(bias.valid(), ref.valid());
    EXPECT_NEAR(out, expected, 0.5 / kQ16One + 1e-9);
  }
}

}  // namespace
}  // namespace wimu::dsp
