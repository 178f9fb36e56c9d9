// Brings the LPC17xx from the 4 MHz internal RC oscillator to the board's PLL0 clock, in the
// order UM10360 4.5.13 prescribes, plus the two traps around it:
//   1. FLASHCFG raised for the target CPU clock first (flash must never be too fast),
//   2. PCLKSEL0/1 written while PLL0 is disconnected (LPC176x errata: they cannot be changed
//      reliably with PLL0 connected),
//   3. PLL0 disconnected and disabled if the boot ROM or a debugger left it running, main
//      oscillator enabled and waited for, PLL0 configured / enabled / locked / connected, each
//      change made effective by the 0xAA, 0x55 feed sequence,
//   4. PCONP: only what the board uses is powered.
// Every wait is bounded: a dead crystal leaves the unit on the internal oscillator and the
// function says so, instead of hanging before the watchdog is running.
#pragma once

#include <cstdint>

#include "bsp/lpc1768/drivers/clock_plan.hpp"
#include "bsp/lpc1768/drivers/system_control_registers.hpp"

namespace wimu::bsp::lpc1768 {

struct ClockSetup {
  Pll0Plan pll;
  std::uint32_t pclksel0 = 0;
  std::uint32_t pclksel1 = 0;
  std::uint32_t pconp = 0;
  bool crystal_above_15mhz = false;  // SCS.OSCRANGE
};

enum class ClockStatus : std::uint8_t {
  running_on_pll = 0,
  invalid_plan,         // nothing was changed
  oscillator_failed,    // main oscillator never became ready: still on the internal RC
  pll_lock_failed,      // PLL0 never locked: the CPU runs from the crystal, undivided
  pll_connect_failed,
};

// Iterations of each status poll before giving up (about 2 ms at 4 MHz per loop of a few
// cycles is far beyond the oscillator's and PLL's start-up times).
inline constexpr std::uint32_t kClockPollLimit = 200'000;

ClockStatus apply_clock_setup(SystemControlRegisters& sc, const ClockSetup& setup);

}  // namespace wimu::bsp::lpc1768
