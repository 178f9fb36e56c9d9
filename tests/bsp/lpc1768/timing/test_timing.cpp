// The microsecond time base, its wake-up match and the sleep decision, across the 2^32 us
// wrap of the counter.
#include <gtest/gtest.h>

#include <cstdint>

#include "bsp/lpc1768/drivers/microsecond_timer.hpp"
#include "bsp/lpc1768/drivers/wake_gate.hpp"

namespace lpc = wimu::bsp::lpc1768;
namespace timer = wimu::bsp::lpc1768::timer;

TEST(TimerPrescale, WholeMegahertzOnly) {
  std::uint32_t pr = 0;
  EXPECT_TRUE(lpc::timer_prescale(25'000'000, 1'000'000, pr));
  EXPECT_EQ(pr, 24u);
  EXPECT_TRUE(lpc::timer_prescale(100'000'000, 1'000'000, pr));
  EXPECT_EQ(pr, 99u);
  EXPECT_TRUE(lpc::timer_prescale(1'000'000, 1'000'000, pr));
  EXPECT_EQ(pr, 0u);
  EXPECT_FALSE(lpc::timer_prescale(12'500'000, 1'000'000, pr));
  EXPECT_FALSE(lpc::timer_prescale(500'000, 1'000'000, pr));
  EXPECT_FALSE(lpc::timer_prescale(25'000'000, 0, pr));
}

TEST(MicrosecondTimer, InitCountsMicrosecondsWithMatchInterruptOnly) {
  lpc::TimerRegisters regs{};
  lpc::MicrosecondTimer t{regs};
  ASSERT_TRUE(t.init(25'000'000));
  EXPECT_EQ(regs.pr, 24u);
  EXPECT_EQ(regs.mcr, timer::kMcrMr0Interrupt);  // no reset, no stop: free-running
  EXPECT_EQ(regs.tcr, timer::kTcrEnable);
  EXPECT_EQ(regs.ctcr, 0u);
  regs.tc = 0xFFFFFFFEu;
  EXPECT_EQ(t.now_us(), 0xFFFFFFFEu);
  EXPECT_FALSE(lpc::MicrosecondTimer{regs}.init(12'345'678));
}

TEST(MicrosecondTimer, WakeupIsTheAbsoluteDeadline) {
  lpc::TimerRegisters regs{};
  lpc::MicrosecondTimer t{regs};
  ASSERT_TRUE(t.init(25'000'000));
  regs.ir = 0;
  t.set_wakeup(0x00000010u);
  EXPECT_EQ(regs.mr[0], 0x00000010u);
  EXPECT_EQ(regs.ir, timer::kIrMr0);  // stale match flag cleared
}

// A simulated counter with the hardware's match rule (interrupt when TC steps onto MR0),
// driven by a loop that asks for 50 Hz ticks as absolute times, across the wrap. Every wake-up
// lands exactly on its tick: no drift, whatever the work or latency in between.
TEST(MicrosecondTimer, FiftyHertzTicksAcrossTheWrapDoNotDrift) {
  lpc::TimerRegisters regs{};
  lpc::MicrosecondTimer t{regs};
  ASSERT_TRUE(t.init(25'000'000));
  const std::uint32_t start = 0xFFFF0000u;  // wraps after about 65 ms
  regs.tc = start;
  std::uint32_t latency = 0;
  for (std::uint32_t k = 1; k <= 20; ++k) {
    const std::uint32_t deadline = start + k * 20'000u;
    // Work done after the previous wake-up, different every time.
    regs.tc = regs.tc + 300u + (latency = (latency * 37u + 11u) % 900u);
    ASSERT_TRUE(lpc::worth_sleeping(t.now_us(), deadline, 20));
    t.set_wakeup(deadline);
    regs.ir = 0;
    std::uint32_t steps = 0;
    while ((regs.ir & timer::kIrMr0) == 0 && steps++ < 40'000u) {
      regs.tc = regs.tc + 1u;
      if (regs.tc == regs.mr[0]) regs.ir = regs.ir | timer::kIrMr0;
    }
    ASSERT_NE(regs.ir & timer::kIrMr0, 0u) << "tick " << k;
    EXPECT_EQ(regs.tc, deadline) << "tick " << k;
    t.on_interrupt();
    EXPECT_EQ(regs.ir, timer::kIrMr0);  // write-1-to-clear of MR0
  }
}

TEST(WorthSleeping, DeadlinesAcrossTheWrap) {
  EXPECT_TRUE(lpc::worth_sleeping(0xFFFFFFF0u, 0x00000010u, 20));   // 32 us ahead
  EXPECT_FALSE(lpc::worth_sleeping(0xFFFFFFF0u, 0x00000004u, 20));  // 20 us: too close
  EXPECT_TRUE(lpc::worth_sleeping(0xFFFFFFF0u, 0x00000005u, 20));   // 21 us
  EXPECT_FALSE(lpc::worth_sleeping(0x00000010u, 0xFFFFFFF0u, 20));  // 32 us in the past
  EXPECT_FALSE(lpc::worth_sleeping(100u, 100u, 0));                  // due now
  EXPECT_TRUE(lpc::worth_sleeping(0u, 0x7FFFFFFFu, 20));             // far but ahead
  EXPECT_FALSE(lpc::worth_sleeping(0u, 0x80000000u, 20));            // ambiguous half: past
}

TEST(WakeGate, AnEventSinceTheIterationBeganPreventsSleep) {
  lpc::WakeGate gate;
  gate.begin_iteration();
  EXPECT_TRUE(gate.may_sleep(1000u, 21'000u, 20));
  gate.signal();  // e.g. the I2C transfer ended while the application ran
  EXPECT_FALSE(gate.may_sleep(1000u, 21'000u, 20));
  gate.begin_iteration();
  EXPECT_TRUE(gate.may_sleep(1000u, 21'000u, 20));
  EXPECT_FALSE(gate.may_sleep(21'000u, 21'000u, 20));  // deadline reached: no sleep either
}
