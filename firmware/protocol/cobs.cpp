#include "firmware/protocol/cobs.hpp"

namespace wimu::fw::protocol {

// Pointers instead of indices, and the code byte taken from the distance the output moved
// since the block's code slot instead of a separate 8-bit counter (which cost a truncation per
// byte): about 8 Cortex-M3 instructions per input byte instead of 15, for zero-rich telemetry
// frames as much as for dense data (docs/m3-profile.md). Output identical to the byte-wise form.
std::size_t cobs_encode(const std::uint8_t* data, std::size_t length, std::uint8_t* out,
                        std::size_t capacity) {
  if (capacity < cobs_max_encoded_size(length)) {
    return 0;
  }
  constexpr std::ptrdiff_t kFullBlock = 0xFF;  // code 0xFF: 254 data bytes, no implied zero
  const std::uint8_t* const end = data + length;
  std::uint8_t* code = out;  // the current block's code slot
  std::uint8_t* write = out + 1;
  while (data != end) {
    const std::uint8_t byte = *data++;
    if (byte != 0) {
      *write++ = byte;
      if (write - code != kFullBlock) {
        continue;
      }
      *code = static_cast<std::uint8_t>(kFullBlock);
      if (data == end) {
        // A full block at the very end of the input: no further (empty) block follows it.
        return static_cast<std::size_t>(write - out);
      }
    } else {
      *code = static_cast<std::uint8_t>(write - code);  // 1 + the bytes before this zero
    }
    code = write++;
  }
  *code = static_cast<std::uint8_t>(write - code);
  return static_cast<std::size_t>(write - out);
}

}  // namespace wimu::fw::protocol
