#include "firmware/protocol/crc16.hpp"

namespace wimu::fw::protocol {

namespace {
// Four bits at a time: a 16-entry table (32 bytes of flash) instead of 256 entries (512 bytes);
// at 50 frames of 30 bytes a second the speed difference does not matter on the board.
constexpr std::uint16_t kNibbleTable[16] = {
    0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5, 0x60C6, 0x70E7,
    0x8108, 0x9129, 0xA14A, 0xB16B, 0xC18C, 0xD1AD, 0xE1CE, 0xF1EF,
};
}  // namespace

std::uint16_t crc16_ccitt_false_update(std::uint16_t crc, const std::uint8_t* data,
                                       std::size_t length) {
  for (std::size_t i = 0; i < length; ++i) {
    const std::uint8_t byte = data[i];
    crc = static_cast<std::uint16_t>((crc << 4) ^ kNibbleTable[((crc >> 12) ^ (byte >> 4)) & 0x0Fu]);
    crc = static_cast<std::uint16_t>((crc << 4) ^ kNibbleTable[((crc >> 12) ^ byte) & 0x0Fu]);
  }
  return crc;
}

}  // namespace wimu::fw::protocol
