// CRC-32/ISO-HDLC (the zlib/Ethernet CRC): reflected polynomial 0xEDB88320, initial value and
// final XOR 0xFFFFFFFF (check value: "123456789" -> 0xCBF43926). Protects settings records.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::fw::settings {

[[nodiscard]] std::uint32_t crc32(const std::uint8_t* data, std::size_t length);

}  // namespace wimu::fw::settings
