// Pure clock arithmetic for the LPC17xx (UM10360 chapter 4): PLL0 settings and their limits,
// flash wait states for a CPU clock, peripheral clock dividers. No registers here, so the
// numbers the board programs are tested on the PC and checked at compile time.
#pragma once

#include <cstdint>

namespace wimu::bsp::lpc1768 {

// PLL0 limits (UM10360 4.5.10): FCCO = 2 * M * Fin / N must lie in 275..550 MHz, with
// M in 6..512, N in 1..32 and Fin in 1..25 MHz (main oscillator); CCLK = FCCO / cclk_div with
// cclk_div in 3..256 (1 and 2 would exceed the CPU maximum from any legal FCCO); CCLK <= 100 MHz.
inline constexpr std::uint32_t kPll0FccoMinHz = 275'000'000;
inline constexpr std::uint32_t kPll0FccoMaxHz = 550'000'000;
inline constexpr std::uint32_t kPll0MultiplierMin = 6;
inline constexpr std::uint32_t kPll0MultiplierMax = 512;
inline constexpr std::uint32_t kPll0PreDividerMin = 1;
inline constexpr std::uint32_t kPll0PreDividerMax = 32;
inline constexpr std::uint32_t kCclkDividerMin = 3;  // CCLKCFG >= 2, as NXP's system_LPC17xx.c checks
inline constexpr std::uint32_t kCclkDividerMax = 256;
inline constexpr std::uint32_t kCclkMaxHz = 100'000'000;

enum class PllError : std::uint8_t {
  none = 0,
  multiplier_out_of_range,
  pre_divider_out_of_range,
  cclk_divider_out_of_range,
  fcco_out_of_range,
  cclk_too_fast,
  input_out_of_range,
};

struct Pll0Plan {
  std::uint32_t multiplier = 0;    // M (PLL0CFG.MSEL holds M - 1)
  std::uint32_t pre_divider = 0;   // N (PLL0CFG.NSEL holds N - 1)
  std::uint32_t cclk_divider = 0;  // CCLKCFG holds cclk_divider - 1
  std::uint32_t fcco_hz = 0;
  std::uint32_t cclk_hz = 0;
  PllError error = PllError::none;

  [[nodiscard]] constexpr bool ok() const { return error == PllError::none; }
  // The value for PLL0CFG.
  [[nodiscard]] constexpr std::uint32_t pll0cfg() const {
    return (multiplier - 1u) | ((pre_divider - 1u) << 16);
  }
  [[nodiscard]] constexpr std::uint32_t cclkcfg() const { return cclk_divider - 1u; }
};

// Checks one choice of M, N and CPU divider for the input clock `fin_hz`; the result carries
// the first violated limit, or the frequencies when all hold. FCCO is computed in 64 bits, so
// no input overflows.
[[nodiscard]] constexpr Pll0Plan plan_pll0(std::uint32_t fin_hz, std::uint32_t multiplier,
                                           std::uint32_t pre_divider,
                                           std::uint32_t cclk_divider) {
  Pll0Plan plan;
  plan.multiplier = multiplier;
  plan.pre_divider = pre_divider;
  plan.cclk_divider = cclk_divider;
  if (fin_hz < 1'000'000u || fin_hz > 25'000'000u) {
    plan.error = PllError::input_out_of_range;
  } else if (multiplier < kPll0MultiplierMin || multiplier > kPll0MultiplierMax) {
    plan.error = PllError::multiplier_out_of_range;
  } else if (pre_divider < kPll0PreDividerMin || pre_divider > kPll0PreDividerMax) {
    plan.error = PllError::pre_divider_out_of_range;
  } else if (cclk_divider < kCclkDividerMin || cclk_divider > kCclkDividerMax) {
    plan.error = PllError::cclk_divider_out_of_range;
  } else {
    const std::uint64_t fcco = 2ull * multiplier * fin_hz / pre_divider;
    if (fcco < kPll0FccoMinHz || fcco > kPll0FccoMaxHz) {
      plan.error = PllError::fcco_out_of_range;
    } else {
      plan.fcco_hz = static_cast<std::uint32_t>(fcco);
      plan.cclk_hz = static_cast<std::uint32_t>(fcco / cclk_divider);
      if (plan.cclk_hz > kCclkMaxHz) plan.error = PllError::cclk_too_fast;
    }
  }
  return plan;
}

// Searches M, N and the CPU divider for a CCLK of exactly `cclk_hz`, preferring the lowest
// FCCO (less power) and then the smallest N. error = fcco_out_of_range when no exact solution.
[[nodiscard]] Pll0Plan find_pll0(std::uint32_t fin_hz, std::uint32_t cclk_hz);

// FLASHCFG.FLASHTIM for a CPU clock: flash accesses take FLASHTIM + 1 CPU clocks, one per
// 20 MHz started (UM10360 table 588: up to 20 MHz -> 0, ..., up to 100 MHz -> 4). Above
// 100 MHz the safe setting 5 (6 clocks) is returned.
[[nodiscard]] constexpr std::uint32_t flash_access_field(std::uint32_t cclk_hz) {
  if (cclk_hz > 100'000'000u) return 5;
  const std::uint32_t clocks = (cclk_hz + 19'999'999u) / 20'000'000u;  // ceil, >= 1
  return clocks == 0 ? 0 : clocks - 1;
}

[[nodiscard]] constexpr std::uint32_t flashcfg_value(std::uint32_t cclk_hz) {
  return (flash_access_field(cclk_hz) << 12) | 0x03Au;  // bits 11:0 keep their reset value
}

// PCLKSELx field for a peripheral clock divider: 1 -> 01, 2 -> 10, 4 -> 00, 8 -> 11 (for the
// CAN blocks 11 means 6, not 8; this board never uses it). Returns 0xFF for other dividers.
[[nodiscard]] constexpr std::uint32_t pclksel_field(std::uint32_t divider) {
  switch (divider) {
    case 1: return 1;
    case 2: return 2;
    case 4: return 0;
    case 8: return 3;
    default: return 0xFF;
  }
}

// The two PCLKSEL bits of a peripheral, as (register index 0/1, bit position).
struct PclkSelect {
  std::uint8_t reg = 0;
  std::uint8_t shift = 0;
};
namespace pclk {
inline constexpr PclkSelect kWatchdog{0, 0};
inline constexpr PclkSelect kTimer0{0, 2};
inline constexpr PclkSelect kTimer1{0, 4};
inline constexpr PclkSelect kUart0{0, 6};
inline constexpr PclkSelect kUart1{0, 8};
inline constexpr PclkSelect kI2c0{0, 14};
inline constexpr PclkSelect kCan1{0, 26};
inline constexpr PclkSelect kCan2{0, 28};
inline constexpr PclkSelect kCanFilter{0, 30};
inline constexpr PclkSelect kI2c1{1, 6};
inline constexpr PclkSelect kTimer2{1, 12};
inline constexpr PclkSelect kTimer3{1, 14};
inline constexpr PclkSelect kUart2{1, 16};
inline constexpr PclkSelect kUart3{1, 18};
inline constexpr PclkSelect kI2c2{1, 20};
}  // namespace pclk

}  // namespace wimu::bsp::lpc1768
