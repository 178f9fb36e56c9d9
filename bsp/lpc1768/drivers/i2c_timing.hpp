// I2C SCL timing for the LPC17xx (UM10360 19.8.5): SCL frequency = PCLK / (I2SCLH + I2SCLL).
// The split keeps each phase at or above the I2C specification's minimum (standard mode:
// tLOW 4.7 us, tHIGH 4.0 us; fast mode: 1.3 us / 0.6 us; fast mode plus: 0.5 / 0.26 us); a
// plain 50 % duty cycle at 400 kHz would give a 1.25 us low phase, below fast mode's 1.3 us.
#pragma once

#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct I2cSclTiming {
  std::uint32_t high_cycles = 0;  // I2SCLH
  std::uint32_t low_cycles = 0;   // I2SCLL
  std::uint32_t actual_hz = 0;    // never above the requested rate
  bool ok = false;                // false: the rate cannot be met with this PCLK
};

[[nodiscard]] I2cSclTiming compute_i2c_scl(std::uint32_t pclk_hz, std::uint32_t bus_hz);

}  // namespace wimu::bsp::lpc1768
