// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR
// (check value: "123456789" -> 0x29B1). Protects every telemetry frame.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::fw::protocol {

inline constexpr std::uint16_t kCrc16Initial = 0xFFFF;

// Continues a CRC over `length` more bytes (start with kCrc16Initial).
[[nodiscard]] std::uint16_t crc16_ccitt_false_update(std::uint16_t crc, const std::uint8_t* data,
                                                     std::size_t length);

[[nodiscard]] inline std::uint16_t crc16_ccitt_false(const std::uint8_t* data,
                                                     std::size_t length) {
  return crc16_ccitt_false_update(kCrc16Initial, data, length);
}

}  // namespace wimu::fw::protocol
