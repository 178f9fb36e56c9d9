// Settings storage of the emulated board: RAM with the flash semantics of bsp::NvStore (and of
// the LPC1768's IAP flash: 4 KiB sectors, 256-byte program units), so the settings code runs
// on it unchanged. It starts erased, like a new unit's flash; it does not survive the run.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/nv_store.hpp"

namespace wimu::bsp::mps2 {

class RamNvStore final : public NvStore {
 public:
  static constexpr std::size_t kSectorBytes = 4096;
  static constexpr std::size_t kSectors = 4;
  static constexpr std::size_t kProgramUnitBytes = 256;

  RamNvStore();

  [[nodiscard]] std::size_t size_bytes() const override { return kSectorBytes * kSectors; }
  [[nodiscard]] std::size_t sector_size_bytes() const override { return kSectorBytes; }
  [[nodiscard]] std::size_t program_unit_bytes() const override { return kProgramUnitBytes; }

  bool read(std::uint32_t offset, std::uint8_t* out, std::size_t length) override;
  bool erase_sector(std::uint32_t offset) override;
  // Refused (false, nothing written) when misaligned, out of range or not erased, as the IAP
  // "compare" step would report.
  bool program(std::uint32_t offset, const std::uint8_t* data, std::size_t length) override;

 private:
  [[nodiscard]] bool in_range(std::uint32_t offset, std::size_t length) const;
  std::uint8_t bytes_[kSectorBytes * kSectors];
};

}  // namespace wimu::bsp::mps2
