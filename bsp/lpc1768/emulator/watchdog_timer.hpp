// The watchdog (UM10360 chapter 28, base 0x40000000; always powered, no PCONP bit). WDTC is
// loaded by a valid feed (0xAA then 0x55 to WDFEED); the counter runs at WDCLK / 4 from the
// first feed after WDEN; at 0 with WDRESET set the chip resets (RSID.WDTR, WDMOD.WDTOF). An
// access to any watchdog register between 0xAA and 0x55 with the watchdog enabled resets the
// chip at once (28.4.3). WDCLK is the 4 MHz IRC (taken as exact: its +-1 % tolerance is not
// modelled), the APB clock or the 32 kHz RTC oscillator per WDCLKSEL. The watchdog interrupt
// (WDRESET clear) is not modelled: enabling it fails the run.
#pragma once

#include <cstdint>

#include "bsp/lpc1768/emulator/peripheral.hpp"

namespace wimu::lpc1768emu {

class WatchdogTimer final : public Peripheral {
 public:
  static constexpr std::uint32_t kBase = 0x40000000u;

  explicit WatchdogTimer(ChipContext& chip) : chip_(chip) { reset(); }

  [[nodiscard]] const char* name() const override { return "WDT"; }
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  void reset() override;
  [[nodiscard]] Picoseconds next_event_ps() const override { return expires_ps_; }
  void advance_to(Picoseconds now_ps) override;
  void on_clock_change() override;

  // WDTOF survives the watchdog's own reset (28.4.1); the board sets it after reset().
  void note_timed_out() { timed_out_ = true; }
  [[nodiscard]] std::uint32_t feeds() const { return feeds_; }

 private:
  [[nodiscard]] std::uint32_t wdclk_hz() const;
  [[nodiscard]] std::uint32_t counter_now() const;
  void restart(std::uint32_t count);

  ChipContext& chip_;
  std::uint32_t wdmod_ = 0;
  std::uint32_t wdtc_ = 0xFF;
  std::uint32_t wdclksel_ = 0;
  bool running_ = false;
  bool feed_armed_ = false;
  bool timed_out_ = false;
  std::uint32_t count_at_base_ = 0xFF;
  Picoseconds base_ps_ = 0;
  Picoseconds expires_ps_ = kNever;
  std::uint32_t feeds_ = 0;
};

}  // namespace wimu::lpc1768emu
