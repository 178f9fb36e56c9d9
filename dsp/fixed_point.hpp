// Fixed-point formats used across dsp/ and the telemetry. The format is in every name:
//   *_q16_m : int32, Q16.16 metres (resolution 15.26 um, range +-32768 m)
#pragma once

#include <cstdint>

namespace wimu::dsp {

inline constexpr int kQ16Shift = 16;
inline constexpr std::int32_t kQ16One = 1 << kQ16Shift;

// Host-side conversions for tests and tools (not for the per-sample path).
constexpr double q16_to_double(std::int32_t value_q16) {
  return static_cast<double>(value_q16) / static_cast<double>(kQ16One);
}

}  // namespace wimu::dsp
