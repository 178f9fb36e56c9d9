#include "bsp/lpc1768/drivers/uart_divisor.hpp"

namespace wimu::bsp::lpc1768 {

UartDivisor compute_uart_divisor(std::uint32_t pclk_hz, std::uint32_t baud) {
  UartDivisor best;
  // DL >= 1 and a fractional factor >= 1 cap the rate at PCLK / 16.
  if (pclk_hz == 0 || pclk_hz > 200'000'000u || baud == 0 || baud > pclk_hz / 16) return best;
  std::uint64_t best_error_scaled = ~0ull;  // |actual - target| * denominator, compared exactly
  std::uint64_t best_denominator = 1;
  for (std::uint32_t mul = 1; mul <= 15; ++mul) {
    for (std::uint32_t add = 0; add < mul; ++add) {
      // DL = PCLK * MUL / (16 * baud * (MUL + ADD)), rounded to nearest.
      const std::uint64_t num = static_cast<std::uint64_t>(pclk_hz) * mul;
      const std::uint64_t den = 16ull * baud * (mul + add);
      std::uint64_t dl = (num + den / 2) / den;
      const std::uint64_t dl_min = add > 0 ? 3 : 1;
      if (dl < dl_min) dl = dl_min;
      if (dl > 0xFFFF) continue;
      // actual = PCLK * MUL / (16 * DL * (MUL + ADD)); error = |num - baud*d| / d with
      // d = 16 * DL * (MUL + ADD). Compare errors as fractions without rounding.
      const std::uint64_t d = 16ull * dl * (mul + add);
      const std::uint64_t target = static_cast<std::uint64_t>(baud) * d;
      const std::uint64_t diff = num > target ? num - target : target - num;
      // diff / d < best_diff / best_d  <=>  diff * best_d < best_diff * d
      // (diff < 2^35 and d < 2^25 for every candidate, so the products fit in 64 bits.)
      const bool better = !best.ok || diff * best_denominator < best_error_scaled * d;
      if (better) {
        best.ok = true;
        best.dl = static_cast<std::uint32_t>(dl);
        best.divaddval = add;
        best.mulval = mul;
        best.actual_baud = static_cast<std::uint32_t>(num / d);
        best.error_ppm =
            static_cast<std::uint32_t>(diff * 1'000'000u / (static_cast<std::uint64_t>(baud) * d));
        best_error_scaled = diff;
        best_denominator = d;
      }
    }
  }
  return best;
}

}  // namespace wimu::bsp::lpc1768
