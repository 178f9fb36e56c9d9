#include "bsp/lpc1768/drivers/clock_plan.hpp"

namespace wimu::bsp::lpc1768 {

Pll0Plan find_pll0(std::uint32_t fin_hz, std::uint32_t cclk_hz) {
  Pll0Plan best;
  best.error = PllError::fcco_out_of_range;
  if (cclk_hz == 0) return best;
  for (std::uint32_t n = kPll0PreDividerMin; n <= kPll0PreDividerMax; ++n) {
    for (std::uint32_t m = kPll0MultiplierMin; m <= kPll0MultiplierMax; ++m) {
      const std::uint64_t numerator = 2ull * m * fin_hz;
      if (numerator % n != 0) continue;  // FCCO must be an integer number of Hz
      const std::uint64_t fcco = numerator / n;
      if (fcco < kPll0FccoMinHz) continue;
      if (fcco > kPll0FccoMaxHz) break;  // grows with m
      if (fcco % cclk_hz != 0) continue;
      const std::uint64_t div = fcco / cclk_hz;
      if (div < kCclkDividerMin || div > kCclkDividerMax) continue;
      const Pll0Plan candidate = plan_pll0(fin_hz, m, n, static_cast<std::uint32_t>(div));
      if (!candidate.ok()) continue;
      if (!best.ok() || candidate.fcco_hz < best.fcco_hz) best = candidate;
    }
  }
  return best;
}

}  // namespace wimu::bsp::lpc1768
