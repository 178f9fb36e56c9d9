// A 32-bit LPC17xx timer as the board's free-running microsecond clock (bsp::Clock) and its
// wake-up alarm. The prescaler makes TC count microseconds, TC wraps every 2^32 us exactly
// like bsp::Clock, and match register 0 holds the next absolute deadline. The application
// computes its 50 Hz ticks as absolute times (start + k * 20 ms), so nothing accumulates
// drift: the board only ever writes a deadline into MR0, never "now + period".
#pragma once

#include <cstdint>

#include "bsp/clock.hpp"
#include "bsp/lpc1768/drivers/timer_registers.hpp"

namespace wimu::bsp::lpc1768 {

// PR for a tick rate: PCLK must be an exact multiple of it (no fractional microseconds).
// Returns false when it is not.
[[nodiscard]] constexpr bool timer_prescale(std::uint32_t pclk_hz, std::uint32_t tick_hz,
                                            std::uint32_t& pr) {
  if (tick_hz == 0 || pclk_hz < tick_hz || pclk_hz % tick_hz != 0) return false;
  pr = pclk_hz / tick_hz - 1u;
  return true;
}

// Whether the CPU may sleep until `deadline_us`: only when the deadline is more than
// `min_lead_us` ahead. A deadline already reached (or so close that the match could pass
// while the registers are being written, and the match interrupt would then only come after
// the counter wraps, 71 minutes later) must be handled at once. Right across the wrap.
[[nodiscard]] constexpr bool worth_sleeping(std::uint32_t now_us, std::uint32_t deadline_us,
                                            std::uint32_t min_lead_us) {
  return time_diff_us(deadline_us, now_us) > static_cast<std::int32_t>(min_lead_us);
}

class MicrosecondTimer final : public bsp::Clock {
 public:
  explicit MicrosecondTimer(TimerRegisters& regs) : regs_(regs) {}
  MicrosecondTimer(const MicrosecondTimer&) = delete;
  MicrosecondTimer& operator=(const MicrosecondTimer&) = delete;

  // Starts counting microseconds from 0. False when PCLK is not a whole number of MHz.
  bool init(std::uint32_t pclk_hz) {
    std::uint32_t pr = 0;
    if (!timer_prescale(pclk_hz, 1'000'000u, pr)) return false;
    regs_.tcr = timer::kTcrReset;
    regs_.ctcr = 0;  // timer mode: count PCLK
    regs_.pr = pr;
    regs_.mcr = timer::kMcrMr0Interrupt;  // interrupt only: no reset, no stop on match
    regs_.ir = 0x3Fu;
    regs_.tcr = timer::kTcrEnable;
    return true;
  }

  [[nodiscard]] std::uint32_t now_us() const override { return regs_.tc; }

  // Arms the wake-up interrupt for the absolute time `deadline_us`.
  void set_wakeup(std::uint32_t deadline_us) {
    regs_.mr[0] = deadline_us;
    regs_.ir = timer::kIrMr0;  // a match of the previous deadline no longer matters
  }

  // The timer's interrupt handler: acknowledges the match.
  void on_interrupt() { regs_.ir = timer::kIrMr0; }

 private:
  TimerRegisters& regs_;
};

}  // namespace wimu::bsp::lpc1768
