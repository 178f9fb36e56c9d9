#include "firmware/protocol/cobs.hpp"

namespace wimu::fw::protocol {

std::size_t cobs_encode(const std::uint8_t* data, std::size_t length, std::uint8_t* out,
                        std::size_t capacity) {
  if (capacity < cobs_max_encoded_size(length)) {
    return 0;
  }
  std::size_t code_index = 0;  // where the current block's code byte goes
  std::size_t write = 1;
  std::uint8_t code = 1;       // 1 + bytes in the current block
  for (std::size_t i = 0; i < length; ++i) {
    if (data[i] == 0) {
      out[code_index] = code;
      code_index = write++;
      code = 1;
      continue;
    }
    out[write++] = data[i];
    ++code;
    if (code == 0xFF) {
      // A full block of 254 non-zero bytes carries no implied zero; at the very end of the
      // input no further (empty) block follows it.
      out[code_index] = code;
      if (i + 1 == length) {
        return write;
      }
      code_index = write++;
      code = 1;
    }
  }
  out[code_index] = code;
  return write;
}

}  // namespace wimu::fw::protocol
