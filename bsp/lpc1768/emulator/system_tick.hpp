// The Cortex-M3 SysTick timer (ARMv7-M ARM B3.3, UM10360 chapter 23) at 0xE000E010: a 24-bit
// down-counter on CCLK (CLKSOURCE = 1); COUNTFLAG; the SysTick exception (15) when TICKINT is
// set. The LPC17xx's alternative clock (STCLK pin, CLKSOURCE = 0) is not modelled: enabling
// the counter on it fails the run.
#pragma once

#include <cstdint>

#include "bsp/lpc1768/emulator/peripheral.hpp"

namespace wimu::lpc1768emu {

class SystemTick {
 public:
  explicit SystemTick(ChipContext& chip) : chip_(chip) {}

  std::uint32_t read(std::uint32_t offset);  // offset from 0xE000E010
  void write(std::uint32_t offset, std::uint32_t value);
  void reset();
  [[nodiscard]] Picoseconds next_event_ps() const;
  // Returns true when the counter wrapped with TICKINT set (the exception becomes pending).
  bool advance_to(Picoseconds now_ps);
  void on_clock_change();

 private:
  [[nodiscard]] bool running() const { return (ctrl_ & 1u) != 0; }
  [[nodiscard]] std::uint32_t current_value() const;
  void rebase(std::uint32_t value);

  ChipContext& chip_;
  std::uint32_t ctrl_ = 0;
  std::uint32_t load_ = 0;
  std::uint32_t value_at_base_ = 0;
  Picoseconds base_ps_ = 0;
  bool count_flag_ = false;
};

}  // namespace wimu::lpc1768emu
