// The sample message (unit -> host, one per 50 Hz tick): 24 payload bytes, 32 on the wire.
//
//   offset size field
//   0      4    sample_index      u32, samples since start (t = index / sample rate)
//   4      2    ut                u16, raw temperature reading in force for this sample
//   6      3    up_oss_method     u24: bits 0..18 UP (raw, already >> (8 - oss)),
//                                      bits 19..20 oss, bits 21..22 method (0 A, 1 B, 2 C),
//                                      bit 23 reserved, 0
//   9      2    temperature_dc    i16, 0.1 degC, saturated (saturate_temperature_dc)
//   11     3    pressure_pa       u24, Pa, saturated (saturate_pressure_pa)
//   14     4    altitude_q16_m    i32, ISA pressure altitude, Q16.16 m, exactly as computed
//   18     4    relative_q16_m    i32, the method's output minus the bias, Q16.16 m
//   22     2    flags             u16, firmware/sample_flags.hpp
//
// Temperature and pressure outside the wire range only come from samples the driver has
// already flagged (the BMP085's range is -40..85 C, 300..1100 hPa); they are clamped by the
// two saturate_* functions below, which the host's replay applies to its recomputed values
// before comparing, so the comparison stays bit-exact.
#pragma once

#include <cstddef>
#include <cstdint>

#include "dsp/method_chain.hpp"
#include "firmware/protocol/frame.hpp"

namespace wimu::fw::protocol {

inline constexpr std::uint32_t kMaxWireUp = (1u << 19) - 1u;  // 19 bits: oss 3 UP
inline constexpr std::int32_t kMinWireTemperatureDc = -32768;
inline constexpr std::int32_t kMaxWireTemperatureDc = 32767;
inline constexpr std::int32_t kMinWirePressurePa = 0;
inline constexpr std::int32_t kMaxWirePressurePa = (1 << 24) - 1;

[[nodiscard]] constexpr std::int16_t saturate_temperature_dc(std::int32_t temperature_dc) {
  return static_cast<std::int16_t>(temperature_dc < kMinWireTemperatureDc ? kMinWireTemperatureDc
                                   : temperature_dc > kMaxWireTemperatureDc ? kMaxWireTemperatureDc
                                                                            : temperature_dc);
}

[[nodiscard]] constexpr std::int32_t saturate_pressure_pa(std::int32_t pressure_pa) {
  return pressure_pa < kMinWirePressurePa   ? kMinWirePressurePa
         : pressure_pa > kMaxWirePressurePa ? kMaxWirePressurePa
                                            : pressure_pa;
}

struct SampleMessage {
  std::uint32_t sample_index = 0;
  std::uint16_t ut = 0;
  std::uint32_t up = 0;     // < 2^(16 + oss)
  std::uint8_t oss = 0;     // 0..3
  dsp::Method method = dsp::Method::b;
  std::int16_t temperature_dc = 0;
  std::int32_t pressure_pa = 0;  // 0..kMaxWirePressurePa
  std::int32_t altitude_q16_m = 0;
  std::int32_t relative_q16_m = 0;
  std::uint16_t flags = 0;
};

[[nodiscard]] bool operator==(const SampleMessage& a, const SampleMessage& b);

// Writes the payload. Fields outside their wire range are clamped (pressure) or masked (UP to
// 19 bits, oss to 2 bits); a method outside A..C is written as 3, which unpack() rejects.
void pack(const SampleMessage& message, std::uint8_t (&payload)[kSamplePayloadBytes]);
// False (and `out` untouched) for a wrong length, a reserved bit set, method 3, or UP that does
// not fit its oss.
bool unpack(const std::uint8_t* payload, std::size_t length, SampleMessage& out);

// pack() + encode_frame(); returns the wire size (kSampleWireBytes) or 0 when it does not fit.
std::size_t encode_sample_frame(std::uint16_t sequence, const SampleMessage& message,
                                std::uint8_t* out, std::size_t capacity);

}  // namespace wimu::fw::protocol
