#include "bsp/mps2-an385/ram_nv_store.hpp"

namespace wimu::bsp::mps2 {

RamNvStore::RamNvStore() {
  for (std::uint8_t& b : bytes_) {
    b = 0xFF;
  }
}

bool RamNvStore::in_range(std::uint32_t offset, std::size_t length) const {
  return offset <= size_bytes() && length <= size_bytes() - offset;
}

bool RamNvStore::read(std::uint32_t offset, std::uint8_t* out, std::size_t length) {
  if (!in_range(offset, length)) {
    return false;
  }
  for (std::size_t i = 0; i < length; ++i) {
    out[i] = bytes_[offset + i];
  }
  return true;
}

bool RamNvStore::erase_sector(std::uint32_t offset) {
  if (offset % kSectorBytes != 0 || !in_range(offset, kSectorBytes)) {
    return false;
  }
  for (std::size_t i = 0; i < kSectorBytes; ++i) {
    bytes_[offset + i] = 0xFF;
  }
  return true;
}

bool RamNvStore::program(std::uint32_t offset, const std::uint8_t* data, std::size_t length) {
  if (offset % kProgramUnitBytes != 0 || length % kProgramUnitBytes != 0 ||
      !in_range(offset, length)) {
    return false;
  }
  for (std::size_t i = 0; i < length; ++i) {
    if (bytes_[offset + i] != 0xFF) {
      return false;
    }
  }
  for (std::size_t i = 0; i < length; ++i) {
    bytes_[offset + i] = data[i];
  }
  return true;
}

}  // namespace wimu::bsp::mps2
