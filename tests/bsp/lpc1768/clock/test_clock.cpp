// PLL0 planning, flash wait states, PCLK selection and the clock start-up sequence against a
// simulated system control block. Expected values come from UM10360 and NXP's CMSIS default
// (PLL0CFG 0x00050063, CCLKCFG 3, FLASHCFG 0x403A for 100 MHz from 12 MHz), or are recomputed
// here in double precision.
#include <gtest/gtest.h>

#include <cmath>

#include "bsp/lpc1768/board.hpp"
#include "bsp/lpc1768/drivers/clock_plan.hpp"
#include "bsp/lpc1768/drivers/system_clock.hpp"

namespace lpc = wimu::bsp::lpc1768;

TEST(Pll0Plan, BoardSettingsGive400MHzFccoAnd100MHzCpu) {
  const lpc::Pll0Plan p = lpc::plan_pll0(12'000'000, 100, 6, 4);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.fcco_hz, 400'000'000u);
  EXPECT_EQ(p.cclk_hz, 100'000'000u);
  EXPECT_EQ(p.pll0cfg(), 0x00050063u);
  EXPECT_EQ(p.cclkcfg(), 3u);
}

TEST(Pll0Plan, FccoRangeIsInclusive275To550MHz) {
  EXPECT_TRUE(lpc::plan_pll0(11'000'000, 25, 2, 3).ok());    // 275 MHz
  EXPECT_TRUE(lpc::plan_pll0(11'000'000, 25, 1, 6).ok());    // 550 MHz
  EXPECT_EQ(lpc::plan_pll0(11'000'000, 26, 1, 6).error, lpc::PllError::fcco_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 11, 1, 3).error, lpc::PllError::fcco_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 50, 6, 4).error, lpc::PllError::fcco_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 150, 6, 4).error, lpc::PllError::fcco_out_of_range);
}

TEST(Pll0Plan, EachLimitIsReported) {
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 5, 1, 4).error, lpc::PllError::multiplier_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 513, 1, 4).error, lpc::PllError::multiplier_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 100, 0, 4).error, lpc::PllError::pre_divider_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 100, 33, 4).error, lpc::PllError::pre_divider_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 100, 6, 2).error, lpc::PllError::cclk_divider_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 100, 6, 257).error,
            lpc::PllError::cclk_divider_out_of_range);
  EXPECT_EQ(lpc::plan_pll0(12'000'000, 100, 6, 3).error, lpc::PllError::cclk_too_fast);  // 133 MHz
  EXPECT_EQ(lpc::plan_pll0(500'000, 100, 1, 4).error, lpc::PllError::input_out_of_range);
}

TEST(Pll0Plan, SearchFindsExactSolutionsWithinLimits) {
  int found = 0;
  for (const std::uint32_t fin : {4'000'000u, 10'000'000u, 12'000'000u, 16'000'000u, 25'000'000u}) {
    for (const std::uint32_t cclk : {100'000'000u, 96'000'000u, 72'000'000u, 48'000'000u}) {
      const lpc::Pll0Plan p = lpc::find_pll0(fin, cclk);
      if (!p.ok()) continue;
      ++found;
      const double fcco = 2.0 * p.multiplier * fin / p.pre_divider;
      EXPECT_DOUBLE_EQ(fcco / p.cclk_divider, static_cast<double>(cclk)) << fin << " " << cclk;
      EXPECT_GE(fcco, 275e6);
      EXPECT_LE(fcco, 550e6);
      EXPECT_GE(p.multiplier, 6u);
      EXPECT_LE(p.multiplier, 512u);
      EXPECT_LE(p.pre_divider, 32u);
      EXPECT_GE(p.cclk_divider, 3u);
    }
  }
  EXPECT_GE(found, 18);
  EXPECT_TRUE(lpc::find_pll0(12'000'000, 100'000'000).ok());
  EXPECT_FALSE(lpc::find_pll0(12'000'000, 0).ok());
}

TEST(FlashConfig, OneWaitStatePer20MHz) {
  EXPECT_EQ(lpc::flash_access_field(4'000'000), 0u);
  EXPECT_EQ(lpc::flash_access_field(20'000'000), 0u);
  EXPECT_EQ(lpc::flash_access_field(20'000'001), 1u);
  EXPECT_EQ(lpc::flash_access_field(40'000'000), 1u);
  EXPECT_EQ(lpc::flash_access_field(60'000'000), 2u);
  EXPECT_EQ(lpc::flash_access_field(80'000'000), 3u);
  EXPECT_EQ(lpc::flash_access_field(100'000'000), 4u);
  EXPECT_EQ(lpc::flash_access_field(120'000'000), 5u);
  EXPECT_EQ(lpc::flashcfg_value(100'000'000), 0x403Au);
}

TEST(PeripheralClock, SelectFieldEncoding) {
  EXPECT_EQ(lpc::pclksel_field(4), 0u);
  EXPECT_EQ(lpc::pclksel_field(1), 1u);
  EXPECT_EQ(lpc::pclksel_field(2), 2u);
  EXPECT_EQ(lpc::pclksel_field(8), 3u);
  EXPECT_EQ(lpc::pclksel_field(3), 0xFFu);
}

namespace {
lpc::ClockSetup board_like_setup() {
  lpc::ClockSetup s;
  s.pll = lpc::plan_pll0(12'000'000, 100, 6, 4);
  s.pclksel0 = 0x00000140u;
  s.pclksel1 = 0x00100000u;
  s.pconp = lpc::sc::kPconpTimer0 | lpc::sc::kPconpUart1 | lpc::sc::kPconpI2c2 | lpc::sc::kPconpGpio;
  return s;
}
}  // namespace

TEST(ClockStartup, ProgramsPllFlashAndPeripheralClocks) {
  lpc::SystemControlRegisters sc{};
  sc.scs = lpc::sc::kScsOscReady;  // the simulated oscillator is ready at once
  // PLL0 left connected by the boot ROM, and locked: the sequence must take it down first.
  sc.pll0stat = lpc::sc::kPll0StatLocked | lpc::sc::kPll0StatEnabled | lpc::sc::kPll0StatConnected;
  sc.pconp = 0x042887DEu;  // reset value: many peripherals powered
  const auto setup = board_like_setup();
  EXPECT_EQ(lpc::apply_clock_setup(sc, setup), lpc::ClockStatus::running_on_pll);
  EXPECT_EQ(sc.flashcfg, 0x403Au);
  EXPECT_EQ(sc.pll0cfg, 0x00050063u);
  EXPECT_EQ(sc.cclkcfg, 3u);
  EXPECT_EQ(sc.clksrcsel, 1u);
  EXPECT_EQ(sc.pll0con, 3u);
  EXPECT_EQ(sc.pll0feed, 0x55u);
  EXPECT_EQ(sc.pclksel0, 0x00000140u);
  EXPECT_EQ(sc.pclksel1, 0x00100000u);
  EXPECT_EQ(sc.pconp, setup.pconp);
  EXPECT_NE(sc.scs & lpc::sc::kScsOscEnable, 0u);
  EXPECT_EQ(sc.scs & lpc::sc::kScsOscRangeHigh, 0u);
}

TEST(ClockStartup, DeadCrystalLeavesTheInternalOscillator) {
  lpc::SystemControlRegisters sc{};
  EXPECT_EQ(lpc::apply_clock_setup(sc, board_like_setup()), lpc::ClockStatus::oscillator_failed);
  EXPECT_EQ(sc.clksrcsel, 0u);
  EXPECT_EQ(sc.pll0con, 0u);
}

TEST(ClockStartup, PllThatNeverLocksIsNotConnected) {
  lpc::SystemControlRegisters sc{};
  sc.scs = lpc::sc::kScsOscReady;
  EXPECT_EQ(lpc::apply_clock_setup(sc, board_like_setup()), lpc::ClockStatus::pll_lock_failed);
  EXPECT_EQ(sc.pll0con, lpc::sc::kPll0ConEnable);  // never connected
  EXPECT_EQ(sc.cclkcfg, 0u);                       // crystal, undivided
}

TEST(ClockStartup, InvalidPlanChangesNothing) {
  lpc::SystemControlRegisters sc{};
  auto setup = board_like_setup();
  setup.pll = lpc::plan_pll0(12'000'000, 150, 6, 4);
  EXPECT_EQ(lpc::apply_clock_setup(sc, setup), lpc::ClockStatus::invalid_plan);
  EXPECT_EQ(sc.flashcfg, 0u);
  EXPECT_EQ(sc.pll0feed, 0u);
}

TEST(BoardDescription, ClocksMeetTheBusAndLinkRates) {
  namespace b = lpc::board;
  EXPECT_EQ(b::kPclkHz, 25'000'000u);
  const auto div = lpc::compute_uart_divisor(b::kPclkHz, b::kLinkBaud);
  ASSERT_TRUE(div.ok);
  const double actual = b::kPclkHz / (16.0 * div.dl * (1.0 + double(div.divaddval) / div.mulval));
  EXPECT_LT(std::fabs(actual - b::kLinkBaud) / b::kLinkBaud, 0.001);
  const auto scl = lpc::compute_i2c_scl(b::kPclkHz, b::kI2cBusHz);
  ASSERT_TRUE(scl.ok);
  EXPECT_LE(scl.actual_hz, b::kI2cBusHz);
  EXPECT_GE(scl.actual_hz, 390'000u);
}
