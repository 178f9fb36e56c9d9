// CAN bit timing for the LPC17xx BTR register. A bit is 1 (sync) + TSEG1 + TSEG2 time quanta
// of (BRP + 1) / PCLK; the sample point sits after sync + TSEG1. The search takes the exact bit
// rate only (a CAN bit rate is not negotiable), TSEG1 1..16 tq, TSEG2 2..8 tq (at least the
// 2 tq information processing time), SJW = min(TSEG2, 4) tq, one sample (SAM = 0, what CiA
// recommends above 125 kbit/s), and picks the sample point nearest the target (CiA 301's
// 87.5 %); among equals, the most quanta per bit (finest resynchronisation).
#pragma once

#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct CanBitTiming {
  bool ok = false;
  std::uint16_t prescaler = 0;        // BRP + 1
  std::uint8_t tseg1_tq = 0;          // 1..16
  std::uint8_t tseg2_tq = 0;          // 2..8
  std::uint8_t sjw_tq = 0;            // 1..4
  std::uint16_t sample_point_permille = 0;
  [[nodiscard]] std::uint32_t quanta_per_bit() const { return 1u + tseg1_tq + tseg2_tq; }
  // The BTR register value (BRP 9:0, SJW 15:14, TESG1 19:16, TESG2 22:20, SAM 23 = 0).
  [[nodiscard]] std::uint32_t btr() const;
};

// ok = false when no prescaler 1..1024 gives the exact rate with 8..25 quanta, or when the
// best sample point is outside [min_permille, max_permille].
CanBitTiming compute_can_bit_timing(std::uint32_t pclk_hz, std::uint32_t bitrate,
                                    std::uint16_t target_permille = 875,
                                    std::uint16_t min_permille = 750,
                                    std::uint16_t max_permille = 900);

}  // namespace wimu::bsp::lpc1768
