// The LPC17xx watchdog, clocked from the 4 MHz internal RC oscillator (independent of the
// PLL and of the crystal), resetting the chip when not fed in time. The board feeds it only
// when the application says a sample was produced (Application::take_watchdog_permission()),
// so a unit that stops sampling is reset rather than left streaming nothing.
#pragma once

#include <cstdint>

#include "bsp/lpc1768/drivers/interrupt_lock.hpp"
#include "bsp/lpc1768/drivers/watchdog_registers.hpp"

namespace wimu::bsp::lpc1768 {

inline constexpr std::uint32_t kInternalRcHz = 4'000'000;

// WDTC for a time-out: the counter runs at wdclk / 4. Clamped to the hardware minimum 0xFF;
// returns 0 when the time-out does not fit in 32 bits.
[[nodiscard]] constexpr std::uint32_t watchdog_count(std::uint32_t timeout_us,
                                                     std::uint32_t wdclk_hz) {
  const std::uint64_t count =
      static_cast<std::uint64_t>(timeout_us) * (wdclk_hz / wdt::kFixedPrescale) / 1'000'000u;
  if (count > 0xFFFF'FFFFull) return 0;
  return count < wdt::kMinimumCount ? wdt::kMinimumCount : static_cast<std::uint32_t>(count);
}

class Watchdog {
 public:
  explicit Watchdog(WatchdogRegisters& regs) : regs_(regs) {}
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  // Whether the last reset was this watchdog's (WDTOF); cleared by start().
  [[nodiscard]] bool timed_out() const { return (regs_.wdmod & wdt::kModTimedOut) != 0; }

  // Enables reset-on-time-out and starts the count (the first feed starts it). Once enabled
  // the watchdog cannot be stopped until the next reset.
  bool start(std::uint32_t timeout_us) {
    const std::uint32_t count = watchdog_count(timeout_us, kInternalRcHz);
    if (count == 0) return false;
    regs_.wdclksel = wdt::kClkSelIrc;
    regs_.wdtc = count;
    regs_.wdmod = wdt::kModEnable | wdt::kModReset;  // also clears WDTOF (written 0)
    feed();
    return true;
  }

  // The feed sequence must not be split by another access to the watchdog (an interrupt
  // touching it between 0xAA and 0x55 resets the chip at once): masked.
  void feed() {
    const InterruptLock lock;
    regs_.wdfeed = 0xAAu;
    regs_.wdfeed = 0x55u;
  }

 private:
  WatchdogRegisters& regs_;
};

}  // namespace wimu::bsp::lpc1768
