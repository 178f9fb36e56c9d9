// Non-volatile storage for settings: IAP flash on the LPC1768, a simulated flash (or a file)
// on the PC. Flash semantics are part of the contract, so the settings code is tested against
// them: erase sets a whole sector to 0xFF, program() writes whole program units into erased
// bytes only, and a power cut can stop either anywhere.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp {

class NvStore {
 public:
  [[nodiscard]] virtual std::size_t size_bytes() const = 0;
  [[nodiscard]] virtual std::size_t sector_size_bytes() const = 0;
  // Granularity and alignment of program(): offset and length are multiples of it.
  [[nodiscard]] virtual std::size_t program_unit_bytes() const = 0;

  virtual bool read(std::uint32_t offset, std::uint8_t* out, std::size_t length) = 0;
  // Erases the sector that contains `offset` (offset must be sector-aligned).
  virtual bool erase_sector(std::uint32_t offset) = 0;
  virtual bool program(std::uint32_t offset, const std::uint8_t* data, std::size_t length) = 0;

 protected:
  NvStore() = default;
  ~NvStore() = default;
  NvStore(const NvStore&) = default;
  NvStore& operator=(const NvStore&) = default;
};

}  // namespace wimu::bsp
