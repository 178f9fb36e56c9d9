// Reset cause decoding (RSID + the fault record) and the watchdog's register use.
#include <gtest/gtest.h>

#include "bsp/lpc1768/drivers/reset_cause.hpp"
#include "bsp/lpc1768/drivers/system_control_registers.hpp"
#include "bsp/lpc1768/drivers/watchdog.hpp"

namespace lpc = wimu::bsp::lpc1768;
namespace sc = wimu::bsp::lpc1768::sc;
using lpc::ResetSource;

TEST(ResetCause, RsidBits) {
  const lpc::FaultRecord none{};
  EXPECT_EQ(lpc::decode_reset(sc::kRsidPowerOn, none).source, ResetSource::power_on);
  EXPECT_EQ(lpc::decode_reset(sc::kRsidExternal, none).source, ResetSource::external);
  EXPECT_EQ(lpc::decode_reset(sc::kRsidWatchdog, none).source, ResetSource::watchdog);
  EXPECT_EQ(lpc::decode_reset(sc::kRsidBrownOut, none).source, ResetSource::brown_out);
  EXPECT_EQ(lpc::decode_reset(0, none).source, ResetSource::software);
  // Brown-out also asserts the reset logic like the pin would: brown-out is the cause.
  EXPECT_EQ(lpc::decode_reset(sc::kRsidBrownOut | sc::kRsidExternal, none).source,
            ResetSource::brown_out);
}

TEST(ResetCause, FaultRecordIsReportedWithItsValues) {
  const lpc::FaultRecord r = lpc::make_fault_record(0x00001234u, 0x00000F01u, 0x00020000u);
  const lpc::ResetInfo info = lpc::decode_reset(0, r);
  EXPECT_EQ(info.source, ResetSource::fault);
  EXPECT_EQ(info.fault_pc, 0x00001234u);
  EXPECT_EQ(info.fault_lr, 0x00000F01u);
  EXPECT_EQ(info.fault_cfsr, 0x00020000u);
}

TEST(ResetCause, PowerOnIgnoresWhateverRamHolds) {
  const lpc::FaultRecord r = lpc::make_fault_record(1, 2, 3);
  EXPECT_EQ(lpc::decode_reset(sc::kRsidPowerOn, r).source, ResetSource::power_on);
}

TEST(ResetCause, CorruptRecordIsNotAFault) {
  lpc::FaultRecord r = lpc::make_fault_record(0x1000u, 0x2000u, 0x1u);
  r.pc ^= 0x10u;  // one bit of the record changed
  EXPECT_FALSE(lpc::fault_record_valid(r));
  EXPECT_EQ(lpc::decode_reset(sc::kRsidWatchdog, r).source, ResetSource::watchdog);
  lpc::FaultRecord random{0xFA17C0DEu, 0, 0, 0, 0};  // right magic, wrong check
  EXPECT_FALSE(lpc::fault_record_valid(random));
}

TEST(Watchdog, CountFromTimeout) {
  // IRC 4 MHz / 4 = 1 MHz: one count per microsecond.
  EXPECT_EQ(lpc::watchdog_count(500'000, 4'000'000), 500'000u);
  EXPECT_EQ(lpc::watchdog_count(10, 4'000'000), 0xFFu);  // hardware minimum
  EXPECT_EQ(lpc::watchdog_count(0xFFFFFFFFu, 100'000'000), 0u);  // does not fit
}

TEST(Watchdog, StartEnablesResetAndFeeds) {
  lpc::WatchdogRegisters regs{};
  regs.wdmod = lpc::wdt::kModTimedOut;  // the last reset was the watchdog's
  lpc::Watchdog wd{regs};
  EXPECT_TRUE(wd.timed_out());
  ASSERT_TRUE(wd.start(500'000));
  EXPECT_EQ(regs.wdclksel, lpc::wdt::kClkSelIrc);
  EXPECT_EQ(regs.wdtc, 500'000u);
  EXPECT_EQ(regs.wdmod, lpc::wdt::kModEnable | lpc::wdt::kModReset);
  EXPECT_FALSE(wd.timed_out());
  EXPECT_EQ(regs.wdfeed, 0x55u);  // the second half of the feed sequence
  regs.wdfeed = 0;
  wd.feed();
  EXPECT_EQ(regs.wdfeed, 0x55u);
}
