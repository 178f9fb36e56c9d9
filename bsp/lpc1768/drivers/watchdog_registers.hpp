// LPC17xx watchdog register block (UM10360 chapter 28, base 0x40000000).
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct WatchdogRegisters {
  volatile std::uint32_t wdmod;     // 0x00 WDEN bit 0, WDRESET bit 1, WDTOF bit 2, WDINT bit 3
  volatile std::uint32_t wdtc;      // 0x04 time-out constant (minimum 0xFF)
  volatile std::uint32_t wdfeed;    // 0x08 0xAA then 0x55
  volatile std::uint32_t wdtv;      // 0x0C current count
  volatile std::uint32_t wdclksel;  // 0x10 0 = IRC, 1 = APB clock, 2 = RTC oscillator
};
static_assert(offsetof(WatchdogRegisters, wdclksel) == 0x10);

namespace wdt {
inline constexpr std::uint32_t kModEnable = 1u << 0;
inline constexpr std::uint32_t kModReset = 1u << 1;
inline constexpr std::uint32_t kModTimedOut = 1u << 2;
inline constexpr std::uint32_t kClkSelIrc = 0u;
// The watchdog clock is divided by a fixed 4 before the counter.
inline constexpr std::uint32_t kFixedPrescale = 4;
inline constexpr std::uint32_t kMinimumCount = 0xFF;
}  // namespace wdt

}  // namespace wimu::bsp::lpc1768
