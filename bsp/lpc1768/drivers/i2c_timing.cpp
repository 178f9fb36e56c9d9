#include "bsp/lpc1768/drivers/i2c_timing.hpp"

namespace wimu::bsp::lpc1768 {
namespace {

std::uint32_t cycles_for_ns(std::uint32_t pclk_hz, std::uint32_t ns) {
  const std::uint64_t product = static_cast<std::uint64_t>(pclk_hz) * ns;
  return static_cast<std::uint32_t>((product + 999'999'999u) / 1'000'000'000u);  // ceil
}

}  // namespace

I2cSclTiming compute_i2c_scl(std::uint32_t pclk_hz, std::uint32_t bus_hz) {
  I2cSclTiming t;
  if (bus_hz == 0 || bus_hz > 1'000'000u || pclk_hz == 0) return t;
  std::uint32_t low_ns = 4700;
  std::uint32_t high_ns = 4000;
  if (bus_hz > 400'000u) {
    low_ns = 500;
    high_ns = 260;
  } else if (bus_hz > 100'000u) {
    low_ns = 1300;
    high_ns = 600;
  }
  // The controller needs at least 4 cycles in each phase (UM10360 19.8.5); the registers
  // are 16 bits wide.
  constexpr std::uint32_t kMinCycles = 4;
  std::uint32_t low = cycles_for_ns(pclk_hz, low_ns);
  std::uint32_t high = cycles_for_ns(pclk_hz, high_ns);
  if (low < kMinCycles) low = kMinCycles;
  if (high < kMinCycles) high = kMinCycles;
  const std::uint32_t period = (pclk_hz + bus_hz - 1) / bus_hz;  // ceil: never faster
  if (low + high < period) {
    const std::uint32_t extra = period - low - high;
    high += extra / 2;
    low += extra - extra / 2;
  }
  if (low > 0xFFFFu || high > 0xFFFFu) return t;
  t.high_cycles = high;
  t.low_cycles = low;
  t.actual_hz = pclk_hz / (low + high);
  t.ok = true;
  return t;
}

}  // namespace wimu::bsp::lpc1768
