// The settings record as stored in one slot of flash (little-endian, 40 bytes):
//
//   offset size field
//   0      4    magic        "WSET" (0x54455357)
//   4      2    format       record format version (1)
//   6      2    body_bytes   24
//   8      4    sequence     u32, one more than the record it replaces
//   12     1    method       0 A, 1 B, 2 C
//   13     1    oss
//   14     2    ma_length
//   16     12   whitening    b0, b1, a1 (i32, Q2.29)
//   28     4    p0_pa        i32
//   32     1    can_node_id
//   33     1    reserved     0
//   34     2    temperature_period_samples
//   36     4    crc32        CRC-32/ISO-HDLC of bytes 0..35
//
// The rest of the program unit it is written in stays 0xFF.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/settings/settings.hpp"

namespace wimu::fw::settings {

inline constexpr std::uint32_t kRecordMagic = 0x54455357u;  // "WSET" in memory order
inline constexpr std::uint16_t kRecordFormat = 1;
inline constexpr std::size_t kRecordBytes = 40;

void write_record(const Settings& settings, std::uint32_t sequence,
                  std::uint8_t (&record)[kRecordBytes]);
// True when the record is intact (magic, format, length, CRC) and every value passes
// check_settings(); then `settings` and `sequence` are filled. Otherwise both are untouched.
bool read_record(const std::uint8_t (&record)[kRecordBytes], Settings& settings,
                 std::uint32_t& sequence);

}  // namespace wimu::fw::settings
