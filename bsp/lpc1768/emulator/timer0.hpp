// TIMER0 (UM10360 chapter 21, base 0x40004000, PCONP bit 1, PCLKSEL0 bits 3:2): the prescaler
// and the 32-bit timer counter in timer mode, the four match registers with their interrupt
// flags. Count and capture inputs, reset/stop on match and external match outputs are not
// modelled: using them fails the run. TC is computed from emulated time, so a read sees the
// exact count of PCLK ticks so far.
#pragma once

#include <cstdint>

#include "bsp/lpc1768/emulator/peripheral.hpp"

namespace wimu::lpc1768emu {

class Timer0 final : public Peripheral {
 public:
  static constexpr std::uint32_t kBase = 0x40004000u;
  static constexpr std::uint32_t kPconpBit = 1u << 1;
  static constexpr int kIrq = 1;

  explicit Timer0(ChipContext& chip) : chip_(chip) { reset(); }

  [[nodiscard]] const char* name() const override { return "TIMER0"; }
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  void reset() override;
  [[nodiscard]] Picoseconds next_event_ps() const override;
  void advance_to(Picoseconds now_ps) override;
  [[nodiscard]] bool irq_asserted() const override { return (ir_ & 0xFu) != 0; }
  void on_clock_change() override { rebase(); }

 private:
  [[nodiscard]] bool counting() const { return (tcr_ & 3u) == 1u; }
  [[nodiscard]] std::uint64_t pclk_ticks_since_base() const;
  [[nodiscard]] std::uint32_t tc_now() const;
  void rebase();
  // The instant TC next becomes `value`, from the base.
  [[nodiscard]] Picoseconds time_of_count(std::uint32_t value) const;

  ChipContext& chip_;
  std::uint32_t ir_ = 0;
  std::uint32_t tcr_ = 0;
  std::uint32_t pr_ = 0;
  std::uint32_t mcr_ = 0;
  std::uint32_t mr_[4] = {};
  std::uint32_t ctcr_ = 0;
  // TC and PC at base_ps_; both move on from there while counting.
  std::uint32_t tc_base_ = 0;
  std::uint32_t pc_base_ = 0;
  Picoseconds base_ps_ = 0;
  // The match instants already turned into IR flags, so a flag is set once per match.
  Picoseconds matched_up_to_ps_ = 0;
};

}  // namespace wimu::lpc1768emu
