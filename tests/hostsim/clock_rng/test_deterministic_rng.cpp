#include "hostsim/deterministic_rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace wimu::hostsim {
namespace {

TEST(DeterministicRng, EngineIsTheStandardMt19937_64) {
  // The standard fixes the 10000th output of a default-seeded mt19937_64 (N4659 29.6.5).
  DeterministicRng rng(5489u);
  std::uint64_t value = 0;
  for (int i = 0; i < 10000; ++i) value = rng.next_u64();
  EXPECT_EQ(value, 9981545732273789042ull);
}

TEST(DeterministicRng, SameSeedSameSequenceDifferentSeedDifferent) {
  DeterministicRng a(42);
  DeterministicRng b(42);
  DeterministicRng c(43);
  int differences = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    if (x != c.normal()) ++differences;
  }
  EXPECT_GT(differences, 990);
}

TEST(DeterministicRng, UniformIsInRangeWithTheRightMoments) {
  DeterministicRng rng(7);
  const int n = 200000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double o = rng.uniform_open();
    ASSERT_GT(o, 0.0);
    ASSERT_LT(o, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  // SE of the mean is sqrt(1/12/n) = 0.00065; of the variance about 0.0002.
  EXPECT_NEAR(mean, 0.5, 0.004);
  EXPECT_NEAR(var, 1.0 / 12.0, 0.0012);
}

TEST(DeterministicRng, NormalHasZeroMeanUnitVarianceAndGaussianTails) {
  DeterministicRng rng(11);
  const int n = 400000;
  double sum = 0.0;
  double sum2 = 0.0;
  double sum4 = 0.0;
  int beyond_2sigma = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    if (std::fabs(x) > 2.0) ++beyond_2sigma;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);   // SE 0.0016
  EXPECT_NEAR(var, 1.0, 0.01);    // SE 0.0022
  EXPECT_NEAR(sum4 / n, 3.0, 0.06);  // Gaussian kurtosis; SE about 0.015
  // P(|x| > 2) = 0.0455 for a normal; SE over n is 0.00033.
  EXPECT_NEAR(static_cast<double>(beyond_2sigma) / n, 0.0455, 0.002);
}

TEST(DeterministicRng, ConsecutiveNormalsAreUncorrelated) {
  DeterministicRng rng(3);
  const int n = 200000;
  double prev = rng.normal();
  double lag1 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    lag1 += x * prev;
    prev = x;
  }
  EXPECT_NEAR(lag1 / n, 0.0, 0.012);  // SE 0.0022
}

TEST(DeterministicRng, BernoulliRateAndDerivedStreams) {
  DeterministicRng rng(9);
  int hits = 0;
  for (int i = 0; i < 100000; ++i) hits += rng.bernoulli(0.02) ? 1 : 0;
  EXPECT_NEAR(hits / 100000.0, 0.02, 0.0015);  // SE 0.00044
  DeterministicRng never(9);
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(never.bernoulli(0.0));
  for (int i = 0; i < 1000; ++i) EXPECT_TRUE(never.bernoulli(1.0));

  EXPECT_EQ(DeterministicRng::derive_seed(1, 0), DeterministicRng::derive_seed(1, 0));
  EXPECT_NE(DeterministicRng::derive_seed(1, 0), DeterministicRng::derive_seed(1, 1));
  EXPECT_NE(DeterministicRng::derive_seed(1, 0), DeterministicRng::derive_seed(2, 0));
}

}  // namespace
}  // namespace wimu::hostsim
