// Consistent Overhead Byte Stuffing (Cheshire & Baker, 1999). The encoded form has no 0x00
// byte, so 0x00 delimits frames and a receiver resynchronises at the next one after any loss.
// Overhead: one byte per started 254 bytes of input (one byte for every telemetry frame).
// Decoding is incremental and lives in frame_decoder.hpp.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::fw::protocol {

inline constexpr std::uint8_t kFrameDelimiter = 0x00;

// Worst-case encoded size of `length` input bytes (without the delimiter).
[[nodiscard]] constexpr std::size_t cobs_max_encoded_size(std::size_t length) {
  return length + length / 254u + 1u;
}

// Encodes `length` bytes into `out` (no delimiter appended). Returns the encoded size, or 0
// when it does not fit in `capacity`.
std::size_t cobs_encode(const std::uint8_t* data, std::size_t length, std::uint8_t* out,
                        std::size_t capacity);

}  // namespace wimu::fw::protocol
