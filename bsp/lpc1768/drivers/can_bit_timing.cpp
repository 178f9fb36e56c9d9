#include "bsp/lpc1768/drivers/can_bit_timing.hpp"

#include "bsp/lpc1768/drivers/can_registers.hpp"

namespace wimu::bsp::lpc1768 {

std::uint32_t CanBitTiming::btr() const {
  return (static_cast<std::uint32_t>(prescaler) - 1u) |
         ((static_cast<std::uint32_t>(sjw_tq) - 1u) << can::kBtrSjwShift) |
         ((static_cast<std::uint32_t>(tseg1_tq) - 1u) << can::kBtrTseg1Shift) |
         ((static_cast<std::uint32_t>(tseg2_tq) - 1u) << can::kBtrTseg2Shift);
}

CanBitTiming compute_can_bit_timing(std::uint32_t pclk_hz, std::uint32_t bitrate,
                                    std::uint16_t target_permille, std::uint16_t min_permille,
                                    std::uint16_t max_permille) {
  CanBitTiming best;
  if (bitrate == 0 || pclk_hz == 0) return best;
  // The best error so far as the exact fraction best_diff / (1000 * best_ntq).
  std::uint64_t best_diff = 0;
  std::uint64_t best_ntq = 0;
  for (std::uint32_t ntq = 25; ntq >= 8; --ntq) {
    const std::uint64_t per_prescaler = static_cast<std::uint64_t>(bitrate) * ntq;
    if (pclk_hz % per_prescaler != 0) continue;
    const std::uint64_t prescaler = pclk_hz / per_prescaler;
    if (prescaler < 1 || prescaler > 1024) continue;
    for (std::uint32_t tseg2 = 2; tseg2 <= 8; ++tseg2) {
      const std::uint32_t tseg1 = ntq - 1u - tseg2;
      if (tseg1 < 1 || tseg1 > 16) continue;
      // |(1 + tseg1) / ntq - target / 1000| = diff / (1000 * ntq), compared exactly by
      // cross-multiplication. ntq runs downwards, so on a tie the first (more quanta) stays.
      const std::uint32_t sp_scaled = (1u + tseg1) * 1000u;
      const std::uint32_t target_scaled = static_cast<std::uint32_t>(target_permille) * ntq;
      const std::uint64_t diff =
          sp_scaled > target_scaled ? sp_scaled - target_scaled : target_scaled - sp_scaled;
      if (best.ok && diff * best_ntq >= best_diff * ntq) continue;
      best_diff = diff;
      best_ntq = ntq;
      best.ok = true;
      best.prescaler = static_cast<std::uint16_t>(prescaler);
      best.tseg1_tq = static_cast<std::uint8_t>(tseg1);
      best.tseg2_tq = static_cast<std::uint8_t>(tseg2);
      best.sjw_tq = static_cast<std::uint8_t>(tseg2 < 4 ? tseg2 : 4);
      best.sample_point_permille = static_cast<std::uint16_t>((sp_scaled + ntq / 2) / ntq);
    }
  }
  if (best.ok &&
      (best.sample_point_permille < min_permille || best.sample_point_permille > max_permille)) {
    best.ok = false;
  }
  return best;
}

}  // namespace wimu::bsp::lpc1768
