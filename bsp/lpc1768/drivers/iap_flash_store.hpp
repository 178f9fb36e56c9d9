// Settings store over the LPC17xx's own flash through the boot ROM's IAP routines
// (UM10360 chapter 32). The store owns a run of 4 KiB sectors (the board: sectors 14 and 15,
// 0xE000..0xFFFF, one per settings slot), which the linker script keeps free of code.
//
//   read          : memory-mapped flash, memcpy
//   erase_sector  : IAP 50 (prepare) + 52 (erase), then the sector is read back as all 0xFF
//   program       : per 256-byte unit: copy into a word-aligned RAM buffer (IAP copies only
//                   from RAM), IAP 50 + 51 (copy RAM to flash), read back and compared.
//                   Units that are not erased are refused (flash bits only go 1 -> 0, and
//                   the LPC17xx's flash ECC forbids programming a line twice).
//
// Each prepare + operation pair runs with interrupts masked: flash cannot be read while the
// ROM erases or writes it, so no interrupt handler (they run from flash) may run, and an
// interrupt between prepare and the operation could undo the prepare. The IAP routines use the
// top 32 bytes of local RAM (kept free by the linker script) and up to 128 bytes of stack.
//
// The IAP entry is a function pointer: the ROM's 0x1FFF1FF1 on the board, a simulated flash in
// the tests.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/nv_store.hpp"

namespace wimu::bsp::lpc1768 {

// The boot ROM's calling convention: command[0] = code, command[1..4] = parameters;
// result[0] = status code, result[1..] = return values.
using IapEntry = void (*)(std::uint32_t* command, std::uint32_t* result);

inline constexpr std::uint32_t kIapRomEntry = 0x1FFF1FF1u;  // Thumb bit set

namespace iap {
inline constexpr std::uint32_t kPrepareSectors = 50;
inline constexpr std::uint32_t kCopyRamToFlash = 51;
inline constexpr std::uint32_t kEraseSectors = 52;
inline constexpr std::uint32_t kBlankCheckSectors = 53;
inline constexpr std::uint32_t kReadPartId = 54;
// Status codes
inline constexpr std::uint32_t kSuccess = 0;
inline constexpr std::uint32_t kInvalidCommand = 1;
inline constexpr std::uint32_t kSrcAddrError = 2;
inline constexpr std::uint32_t kDstAddrError = 3;
inline constexpr std::uint32_t kSrcAddrNotMapped = 4;
inline constexpr std::uint32_t kDstAddrNotMapped = 5;
inline constexpr std::uint32_t kCountError = 6;
inline constexpr std::uint32_t kInvalidSector = 7;
inline constexpr std::uint32_t kSectorNotBlank = 8;
inline constexpr std::uint32_t kSectorNotPrepared = 9;
inline constexpr std::uint32_t kCompareError = 10;
inline constexpr std::uint32_t kBusy = 11;
}  // namespace iap

struct IapStoreConfig {
  IapEntry entry = nullptr;
  const std::uint8_t* flash = nullptr;   // where flash address `base_address` is mapped
  std::uint32_t base_address = 0xE000;   // flash address of the first sector
  std::uint32_t first_sector = 14;       // its sector number (one of the 4 KiB sectors 0..15)
  std::uint32_t sector_count = 2;
  std::uint32_t cclk_khz = 100'000;      // the ROM times erase and write from it
};

// Why the last failed operation failed (0 = none): the IAP status, or one of these.
inline constexpr std::uint32_t kStoreErrorBounds = 0x100;       // offset/length outside/misaligned
inline constexpr std::uint32_t kStoreErrorNotErased = 0x101;    // program over programmed bytes
inline constexpr std::uint32_t kStoreErrorVerify = 0x102;       // read-back differs
inline constexpr std::uint32_t kStoreErrorConfig = 0x103;       // invalid configuration

class IapFlashStore final : public bsp::NvStore {
 public:
  static constexpr std::uint32_t kSectorBytes = 4096;
  static constexpr std::uint32_t kProgramUnitBytes = 256;

  explicit IapFlashStore(const IapStoreConfig& config);
  IapFlashStore(const IapFlashStore&) = delete;
  IapFlashStore& operator=(const IapFlashStore&) = delete;

  [[nodiscard]] std::size_t size_bytes() const override;
  [[nodiscard]] std::size_t sector_size_bytes() const override { return kSectorBytes; }
  [[nodiscard]] std::size_t program_unit_bytes() const override { return kProgramUnitBytes; }

  bool read(std::uint32_t offset, std::uint8_t* out, std::size_t length) override;
  bool erase_sector(std::uint32_t offset) override;
  bool program(std::uint32_t offset, const std::uint8_t* data, std::size_t length) override;

  [[nodiscard]] std::uint32_t last_error() const { return last_error_; }
  // The RAM buffer the ROM copies from (a simulated flash resolves its address through it).
  [[nodiscard]] const std::uint8_t* staging_buffer() const { return staging_; }

 private:
  bool fail(std::uint32_t error);
  // prepare + `command` on `sector`, masked; returns the IAP status.
  std::uint32_t prepared_call(std::uint32_t sector, std::uint32_t* command);
  [[nodiscard]] bool config_valid() const;

  IapStoreConfig config_;
  std::uint32_t last_error_ = 0;
  alignas(4) std::uint8_t staging_[kProgramUnitBytes] = {};
};

}  // namespace wimu::bsp::lpc1768
