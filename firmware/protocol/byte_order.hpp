// Little-endian field access for the telemetry payloads and the settings records. Every
// multi-byte field on the wire and in flash is little-endian (the Cortex-M3's own order), read
// and written byte by byte so that no unaligned access or host byte order is involved.
#pragma once

#include <cstdint>

namespace wimu::fw::protocol {

inline void put_u16(std::uint8_t* out, std::uint16_t value) {
  out[0] = static_cast<std::uint8_t>(value & 0xFFu);
  out[1] = static_cast<std::uint8_t>(value >> 8);
}

inline void put_u24(std::uint8_t* out, std::uint32_t value) {
  out[0] = static_cast<std::uint8_t>(value & 0xFFu);
  out[1] = static_cast<std::uint8_t>((value >> 8) & 0xFFu);
  out[2] = static_cast<std::uint8_t>((value >> 16) & 0xFFu);
}

inline void put_u32(std::uint8_t* out, std::uint32_t value) {
  out[0] = static_cast<std::uint8_t>(value & 0xFFu);
  out[1] = static_cast<std::uint8_t>((value >> 8) & 0xFFu);
  out[2] = static_cast<std::uint8_t>((value >> 16) & 0xFFu);
  out[3] = static_cast<std::uint8_t>(value >> 24);
}

inline void put_i16(std::uint8_t* out, std::int16_t value) {
  put_u16(out, static_cast<std::uint16_t>(value));
}

inline void put_i32(std::uint8_t* out, std::int32_t value) {
  put_u32(out, static_cast<std::uint32_t>(value));
}

[[nodiscard]] inline std::uint16_t get_u16(const std::uint8_t* in) {
  return static_cast<std::uint16_t>(in[0] | (in[1] << 8));
}

[[nodiscard]] inline std::uint32_t get_u24(const std::uint8_t* in) {
  return static_cast<std::uint32_t>(in[0]) | (static_cast<std::uint32_t>(in[1]) << 8) |
         (static_cast<std::uint32_t>(in[2]) << 16);
}

[[nodiscard]] inline std::uint32_t get_u32(const std::uint8_t* in) {
  return static_cast<std::uint32_t>(in[0]) | (static_cast<std::uint32_t>(in[1]) << 8) |
         (static_cast<std::uint32_t>(in[2]) << 16) | (static_cast<std::uint32_t>(in[3]) << 24);
}

[[nodiscard]] inline std::int16_t get_i16(const std::uint8_t* in) {
  return static_cast<std::int16_t>(get_u16(in));
}

[[nodiscard]] inline std::int32_t get_i32(const std::uint8_t* in) {
  return static_cast<std::int32_t>(get_u32(in));
}

}  // namespace wimu::fw::protocol
