// UART baud-rate divisor for the LPC17xx (UM10360 14.4.12): 
//   baud = PCLK / (16 * DL * (1 + DIVADDVAL / MULVAL))
// with DL = 256 * DLM + DLL in 1..65535, 1 <= MULVAL <= 15, 0 <= DIVADDVAL < MULVAL, and
// DL >= 3 whenever the fractional divider is active (DIVADDVAL > 0). Every pair
// (DIVADDVAL, MULVAL) is tried with the nearest DL; the smallest error wins, the plain
// divider (DIVADDVAL = 0) on a tie.
#pragma once

#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct UartDivisor {
  std::uint32_t dl = 0;          // DLM:DLL
  std::uint32_t divaddval = 0;
  std::uint32_t mulval = 1;
  std::uint32_t actual_baud = 0;  // rounded down
  std::uint32_t error_ppm = 0;    // |actual - target| / target, in parts per million
  bool ok = false;

  // The value for the FDR register.
  [[nodiscard]] constexpr std::uint32_t fdr() const { return divaddval | (mulval << 4); }
};

[[nodiscard]] UartDivisor compute_uart_divisor(std::uint32_t pclk_hz, std::uint32_t baud);

}  // namespace wimu::bsp::lpc1768
