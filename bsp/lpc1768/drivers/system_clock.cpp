#include "bsp/lpc1768/drivers/system_clock.hpp"

namespace wimu::bsp::lpc1768 {
namespace {

void feed(SystemControlRegisters& sc) {
  sc.pll0feed = 0xAA;
  sc.pll0feed = 0x55;
}

bool wait_for(const volatile std::uint32_t& reg, std::uint32_t mask, std::uint32_t value) {
  for (std::uint32_t i = 0; i < kClockPollLimit; ++i) {
    if ((reg & mask) == value) return true;
  }
  return false;
}

}  // namespace

ClockStatus apply_clock_setup(SystemControlRegisters& sc, const ClockSetup& setup) {
  if (!setup.pll.ok()) return ClockStatus::invalid_plan;

  // Flash wait states for the final clock; also correct (only slower) for the RC clock.
  sc.flashcfg = flashcfg_value(setup.pll.cclk_hz);

  // PLL0 off the CPU clock path and stopped.
  if ((sc.pll0stat & sc::kPll0StatConnected) != 0) {
    sc.pll0con = sc::kPll0ConEnable;
    feed(sc);
  }
  sc.pll0con = 0;
  feed(sc);

  // Peripheral clocks while PLL0 is disconnected (errata), and power only for what is used.
  sc.pclksel0 = setup.pclksel0;
  sc.pclksel1 = setup.pclksel1;
  sc.pconp = setup.pconp;

  // Main oscillator.
  // Read-modify-write keeps the read-only OSCSTAT bit out of the way of the written bits.
  sc.scs = (sc.scs & ~sc::kScsOscRangeHigh) | sc::kScsOscEnable |
           (setup.crystal_above_15mhz ? sc::kScsOscRangeHigh : 0u);
  if (!wait_for(sc.scs, sc::kScsOscReady, sc::kScsOscReady)) {
    return ClockStatus::oscillator_failed;
  }
  sc.cclkcfg = 0;  // run at the crystal frequency while PLL0 starts
  sc.clksrcsel = sc::kClkSrcMainOscillator;

  sc.pll0cfg = setup.pll.pll0cfg();
  feed(sc);
  sc.pll0con = sc::kPll0ConEnable;
  feed(sc);
  // The CPU divider must be set before connecting: the FCCO itself is far too fast.
  sc.cclkcfg = setup.pll.cclkcfg();
  if (!wait_for(sc.pll0stat, sc::kPll0StatLocked, sc::kPll0StatLocked)) {
    sc.cclkcfg = 0;  // keep running from the crystal, undivided
    return ClockStatus::pll_lock_failed;
  }
  sc.pll0con = sc::kPll0ConEnable | sc::kPll0ConConnect;
  feed(sc);
  const std::uint32_t running = sc::kPll0StatEnabled | sc::kPll0StatConnected;
  if (!wait_for(sc.pll0stat, running, running)) {
    return ClockStatus::pll_connect_failed;
  }
  return ClockStatus::running_on_pll;
}

}  // namespace wimu::bsp::lpc1768
