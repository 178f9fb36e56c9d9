// Bartlett's whiteness test and the FPE order check on series whose nature is known.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tests/tools/identify/arma_simulation.hpp"
#include "tools/identify/order_check.hpp"
#include "tools/identify/whiteness.hpp"

namespace wimu::tools::identify {
namespace {

std::vector<double> white(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = normal(rng);
  return x;
}

TEST(Bartlett, WhiteNoisePassesAtAbout95Percent) {
  int pass = 0;
  const int trials = 1000;
  for (int i = 0; i < trials; ++i) pass += bartlett_whiteness(white(300, 10u + static_cast<unsigned>(i))).white ? 1 : 0;
  // 95 % test; the Kolmogorov bound is slightly conservative for q = 149. Binomial SD at 1000
  // trials is 0.7 %: accept 92..99.5 %.
  EXPECT_GE(pass, 920);
  EXPECT_LE(pass, 995);
}

TEST(Bartlett, CorrelatedSeriesFails) {
  int fail = 0;
  for (unsigned s = 0; s < 100; ++s) fail += bartlett_whiteness(testing::simulate_arma11(-0.86, -0.52, 1.0, 300, s)).white ? 0 : 1;
  EXPECT_GE(fail, 95);
}

TEST(Bartlett, StatisticOfAPureToneIsLarge) {
  std::vector<double> x(300);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::sin(2 * M_PI * 10.0 * static_cast<double>(k) / 300.0);
  auto r = bartlett_whiteness(x);
  // All power in bin 10: C_j = 0 up to 9, 1 from 10 on: max |C - j/q| = 1 - 10/149.
  EXPECT_NEAR(r.statistic, 1.0 - 10.0 / 149.0, 1e-9);
  EXPECT_EQ(r.q, 149u);
  EXPECT_NEAR(r.bound, 1.36 / std::sqrt(149.0), 1e-12);
  EXPECT_FALSE(r.white);
}

TEST(Fpe, FormulaAndArma11OnKnownArma11Series) {
  int arma11_best = 0, beats_ar1 = 0, beats_ar2 = 0;
  const int trials = 100;
  for (int i = 0; i < trials; ++i) {
    auto y = testing::simulate_arma11(-0.86, -0.52, 0.3, 300, 500u + static_cast<unsigned>(i));
    double mean = 0;
    for (double v : y) mean += v;
    mean /= 300.0;
    for (double& v : y) v -= mean;
    auto check = check_orders(y);
    ASSERT_EQ(check.fits.size(), 8u);
    const auto& f = check.fits[0];
    EXPECT_NEAR(f.fpe, f.v * (1 + 2.0 / 296.0) / (1 - 2.0 / 296.0), 1e-15);
    arma11_best += check.arma11_best ? 1 : 0;
    beats_ar1 += f.fpe < check.fits[4].fpe ? 1 : 0;
    beats_ar2 += f.fpe < check.fits[5].fpe ? 1 : 0;
  }
  // AR(1) cannot represent the MA zero: ARMA(1,1) wins against it nearly always; AR(2) is a
  // closer approximation. Against all seven others (FPE overfits in roughly 15 % per extra
  // parameter), ARMA(1,1) must still be the best in most windows.
  EXPECT_GE(beats_ar1, 95);
  EXPECT_GE(beats_ar2, 70);
  EXPECT_GE(arma11_best, 40);
}

TEST(Fpe, Ar2SeriesPrefersAr2OverArma11) {
  // y = 1.2 y1 - 0.5 y2 + e: an AR(2) with complex roots that ARMA(1,1) cannot follow.
  int ar2_better = 0;
  for (unsigned s = 0; s < 50; ++s) {
    std::mt19937_64 rng(s);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::vector<double> y(800, 0.0);
    for (std::size_t k = 2; k < y.size(); ++k) y[k] = 1.2 * y[k - 1] - 0.5 * y[k - 2] + normal(rng);
    std::vector<double> w(y.end() - 300, y.end());
    double mean = 0;
    for (double v : w) mean += v;
    for (double& v : w) v -= mean / 300.0;
    auto check = check_orders(w);
    ar2_better += check.fits[5].fpe < check.fits[0].fpe ? 1 : 0;
  }
  EXPECT_GE(ar2_better, 45);
}

}  // namespace
}  // namespace wimu::tools::identify
