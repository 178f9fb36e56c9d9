// Bit timing: hand-derived register values for the usual clocks, and against an independent
// brute force in double precision over many clocks and rates (exact rate, constraints,
// nearest sample point).
#include <gtest/gtest.h>

#include <cmath>

#include "bsp/lpc1768/drivers/can_bit_timing.hpp"

namespace wimu::bsp::lpc1768 {
namespace {

TEST(CanBitTiming, HandDerivedValues) {
  // 24 MHz / 500 kbit/s = 48 = 3 x 16 tq: 1 + 13 + 2 -> 14/16 = 87.5 %.
  CanBitTiming t = compute_can_bit_timing(24'000'000, 500'000);
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.prescaler, 3);
  EXPECT_EQ(t.tseg1_tq, 13);
  EXPECT_EQ(t.tseg2_tq, 2);
  EXPECT_EQ(t.sjw_tq, 2);
  EXPECT_EQ(t.sample_point_permille, 875);
  // BRP 2, SJW 1 (2-1) << 14, TSEG1 12 << 16, TSEG2 1 << 20.
  EXPECT_EQ(t.btr(), 2u | (1u << 14) | (12u << 16) | (1u << 20));

  // 50 MHz: 100 = 5 x 20 tq: 1 + 16 + 3 -> 85 %, the best with TSEG1 <= 16.
  t = compute_can_bit_timing(50'000'000, 500'000);
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.prescaler, 5);
  EXPECT_EQ(t.tseg1_tq, 16);
  EXPECT_EQ(t.tseg2_tq, 3);
  EXPECT_EQ(t.sjw_tq, 3);
  EXPECT_EQ(t.sample_point_permille, 850);

  // 25 MHz (PCLK = CCLK/4, the reset default): 50 = 5 x 10 or 2 x 25 tq.
  // 10 tq: 1 + 7 + 2 = 80 %; 25 tq: at most 1 + 16 + 8 = 68 %. -> 80 %.
  t = compute_can_bit_timing(25'000'000, 500'000);
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.prescaler, 5);
  EXPECT_EQ(t.quanta_per_bit(), 10u);
  EXPECT_EQ(t.sample_point_permille, 800);

  // 100 MHz: 200 = 10 x 20 tq -> 85 %.
  t = compute_can_bit_timing(100'000'000, 500'000);
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.prescaler, 10);
  EXPECT_EQ(t.sample_point_permille, 850);

  // 48 MHz, 1 Mbit/s: 48 = 3 x 16 -> 87.5 %; 125 kbit/s at 25 MHz: 200 = 8 x 25 or 10 x 20...
  t = compute_can_bit_timing(48'000'000, 1'000'000);
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.sample_point_permille, 875);
}

TEST(CanBitTiming, ImpossibleRatesAreRefused) {
  EXPECT_FALSE(compute_can_bit_timing(25'000'000, 0).ok);
  EXPECT_FALSE(compute_can_bit_timing(0, 500'000).ok);
  EXPECT_FALSE(compute_can_bit_timing(25'000'000, 3'000'000).ok);  // < 8 tq per bit
  EXPECT_FALSE(compute_can_bit_timing(25'000'001, 500'000).ok);    // no exact prescaler
  // 12 MHz at 500 kbit/s: 24 tq (68.. %) or 12 tq: 1 + 9 + 2 = 83.3 % -> accepted;
  // with a window of [86 %, 90 %] nothing fits.
  EXPECT_TRUE(compute_can_bit_timing(12'000'000, 500'000).ok);
  EXPECT_FALSE(compute_can_bit_timing(12'000'000, 500'000, 875, 860, 900).ok);
}

TEST(CanBitTiming, AgreesWithABruteForceOverManyClocks) {
  const std::uint32_t rates[] = {125'000, 250'000, 500'000, 1'000'000};
  int checked = 0;
  for (std::uint32_t pclk = 8'000'000; pclk <= 100'000'000; pclk += 500'000) {
    for (std::uint32_t rate : rates) {
      // Independent: every (brp, tseg1, tseg2) in double precision.
      double best_err = 1e9;
      int best_ntq = 0;
      for (int brp = 1; brp <= 1024; ++brp) {
        for (int t1 = 1; t1 <= 16; ++t1) {
          for (int t2 = 2; t2 <= 8; ++t2) {
            const int ntq = 1 + t1 + t2;
            if (ntq < 8 || ntq > 25) continue;
            if (static_cast<double>(pclk) / (brp * ntq) != static_cast<double>(rate)) continue;
            const double err = std::fabs((1.0 + t1) / ntq - 0.875);
            if (err < best_err - 1e-12 || (std::fabs(err - best_err) <= 1e-12 && ntq > best_ntq)) {
              best_err = err;
              best_ntq = ntq;
            }
          }
        }
      }
      const CanBitTiming t = compute_can_bit_timing(pclk, rate, 875, 0, 1000);
      ASSERT_EQ(t.ok, best_ntq != 0) << pclk << " " << rate;
      if (!t.ok) continue;
      ++checked;
      const double bit_hz = static_cast<double>(pclk) / (t.prescaler * t.quanta_per_bit());
      EXPECT_EQ(bit_hz, static_cast<double>(rate));
      EXPECT_EQ(static_cast<int>(t.quanta_per_bit()), best_ntq) << pclk << " " << rate;
      EXPECT_NEAR(std::fabs((1.0 + t.tseg1_tq) / t.quanta_per_bit() - 0.875), best_err, 1e-12);
      EXPECT_GE(t.tseg2_tq, 2);
      EXPECT_LE(t.tseg1_tq, 16);
      EXPECT_LE(t.sjw_tq, t.tseg2_tq);
      EXPECT_LE(t.sjw_tq, 4);
      EXPECT_LE(t.btr() >> 23, 0u);  // SAM = 0, nothing above bit 22
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace wimu::bsp::lpc1768
