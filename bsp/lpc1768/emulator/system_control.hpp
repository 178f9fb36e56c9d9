// SYSCON (UM10360 chapters 3 and 4, base 0x400FC000): flash accelerator configuration, PLL0
// with its feed sequence and lock, the clock source and dividers, PCONP, PCLKSEL0/1, RSID and
// the main oscillator. PLL1 (USB) and the external interrupt registers are stored, nothing
// more. What the manual forbids fails the run (ChipContext::fail) with the register address:
//   - a PLL0FEED write out of order (0x55 without 0xAA just before, any other value, or another
//     SYSCON access between 0xAA and 0x55; UM10360 4.5.8),
//   - PLL0 connected before PLOCK0, connected while disabled, or disabled and disconnected in
//     the same feed (4.5.13 steps 1-2); PLL0CFG changed while PLL0 is enabled (step 6),
//   - FCCO outside 275..550 MHz or CCLK above 100 MHz (4.5.10, 4.7.1), CCLKCFG 0 or 1 with
//     PLL0 connected (4.7.1),
//   - CLKSRCSEL changed while PLL0 is connected (4.4.1), the main oscillator selected before
//     OSCSTAT (3.7.1),
//   - PCLKSEL0/1 written while PLL0 is connected (LPC176x errata sheet, PCLKSELx.1),
//   - fewer flash access clocks (FLASHCFG.FLASHTIM + 1) than CCLK needs (table 588; the
//     emulator does not slow the CPU by them, see board.hpp).
#pragma once

#include <cstdint>

#include "bsp/lpc1768/emulator/peripheral.hpp"

namespace wimu::lpc1768emu {

struct SystemControlConfig {
  std::uint32_t crystal_hz = 12'000'000;
  Picoseconds oscillator_start_ps = 1'000 * kPsPerMicrosecond;  // crystal start-up (assumed)
  Picoseconds pll_lock_ps = 100 * kPsPerMicrosecond;            // no figure in UM10360 (assumed)
};

class SystemControl final : public Peripheral {
 public:
  static constexpr std::uint32_t kBase = 0x400FC000u;
  static constexpr std::uint32_t kIrcHz = 4'000'000;  // UM10360 4.3.2

  SystemControl(ChipContext& chip, const SystemControlConfig& config);

  [[nodiscard]] const char* name() const override { return "SYSCON"; }
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  void reset() override;
  [[nodiscard]] Picoseconds next_event_ps() const override;
  void advance_to(Picoseconds now_ps) override;

  [[nodiscard]] std::uint32_t cclk_hz() const { return cclk_hz_; }
  [[nodiscard]] std::uint32_t pclk_hz(std::uint8_t reg, std::uint8_t shift) const;
  [[nodiscard]] std::uint32_t pconp() const { return pconp_; }
  [[nodiscard]] bool pll0_connected() const { return pll_connected_; }
  [[nodiscard]] std::uint32_t pll0_multiplier() const { return (pll_cfg_ & 0x7FFFu) + 1u; }
  [[nodiscard]] std::uint32_t pll0_pre_divider() const { return ((pll_cfg_ >> 16) & 0xFFu) + 1u; }
  // RSID as the reset that just happened sets it (UM10360 3.4.1).
  void note_reset(ResetKind kind);

 private:
  void apply_feed();
  void update_cclk(std::uint32_t offset);
  [[nodiscard]] std::uint32_t pll_input_hz() const;
  [[nodiscard]] std::uint64_t fcco_hz() const;
  [[nodiscard]] std::uint32_t pll0stat() const;
  void fail(const char* what, std::uint32_t offset);

  ChipContext& chip_;
  SystemControlConfig config_;
  std::uint32_t flashcfg_ = 0;
  std::uint32_t pll_con_hold_ = 0;
  std::uint32_t pll_cfg_hold_ = 0;
  std::uint32_t pll_cfg_ = 0;
  bool pll_enabled_ = false;
  bool pll_connected_ = false;
  Picoseconds pll_lock_at_ps_ = kNever;
  bool feed_armed_ = false;  // 0xAA written, 0x55 due next
  std::uint32_t pll1_[4] = {};
  std::uint32_t pcon_ = 0;
  std::uint32_t pconp_ = 0;
  std::uint32_t cclkcfg_ = 0;
  std::uint32_t usbclkcfg_ = 0;
  std::uint32_t clksrcsel_ = 0;
  std::uint32_t ext_[4] = {};
  std::uint32_t rsid_ = 0;
  std::uint32_t scs_ = 0;
  Picoseconds oscillator_ready_at_ps_ = kNever;
  std::uint32_t pclksel_[2] = {};
  std::uint32_t clkoutcfg_ = 0;
  std::uint32_t cclk_hz_ = kIrcHz;
};

}  // namespace wimu::lpc1768emu
