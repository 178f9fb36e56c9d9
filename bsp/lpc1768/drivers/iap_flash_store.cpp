#include "bsp/lpc1768/drivers/iap_flash_store.hpp"

#include <cstdint>
#include <cstring>

#include "bsp/lpc1768/drivers/interrupt_lock.hpp"

namespace wimu::bsp::lpc1768 {

IapFlashStore::IapFlashStore(const IapStoreConfig& config) : config_(config) {}

bool IapFlashStore::config_valid() const {
  // Only sectors 0..15 are 4 KiB (16..29 are 32 KiB), and sector n starts at n * 4 KiB.
  return config_.entry != nullptr && config_.flash != nullptr && config_.sector_count > 0 &&
         config_.first_sector + config_.sector_count <= 16 &&
         config_.base_address == config_.first_sector * kSectorBytes;
}

std::size_t IapFlashStore::size_bytes() const {
  return config_valid() ? config_.sector_count * kSectorBytes : 0;
}

bool IapFlashStore::fail(std::uint32_t error) {
  last_error_ = error;
  return false;
}

bool IapFlashStore::read(std::uint32_t offset, std::uint8_t* out, std::size_t length) {
  if (!config_valid()) return fail(kStoreErrorConfig);
  if (out == nullptr || offset > size_bytes() || length > size_bytes() - offset) {
    return fail(kStoreErrorBounds);
  }
  std::memcpy(out, config_.flash + offset, length);
  return true;
}

std::uint32_t IapFlashStore::prepared_call(std::uint32_t sector, std::uint32_t* command) {
  std::uint32_t prepare[5] = {iap::kPrepareSectors, sector, sector, 0, 0};
  std::uint32_t result[5] = {};
  const InterruptLock lock;
  config_.entry(prepare, result);
  if (result[0] != iap::kSuccess) return result[0];
  result[0] = iap::kBusy;
  config_.entry(command, result);
  return result[0];
}

bool IapFlashStore::erase_sector(std::uint32_t offset) {
  if (!config_valid()) return fail(kStoreErrorConfig);
  if (offset % kSectorBytes != 0 || offset >= size_bytes()) return fail(kStoreErrorBounds);
  const std::uint32_t sector = config_.first_sector + offset / kSectorBytes;
  std::uint32_t command[5] = {iap::kEraseSectors, sector, sector, config_.cclk_khz, 0};
  const std::uint32_t status = prepared_call(sector, command);
  if (status != iap::kSuccess) return fail(status);
  const std::uint8_t* p = config_.flash + offset;
  for (std::size_t i = 0; i < kSectorBytes; ++i) {
    if (p[i] != 0xFF) return fail(kStoreErrorVerify);
  }
  last_error_ = 0;
  return true;
}

bool IapFlashStore::program(std::uint32_t offset, const std::uint8_t* data, std::size_t length) {
  if (!config_valid()) return fail(kStoreErrorConfig);
  if (data == nullptr || offset % kProgramUnitBytes != 0 || length % kProgramUnitBytes != 0 ||
      offset > size_bytes() || length > size_bytes() - offset) {
    return fail(kStoreErrorBounds);
  }
  // All of it must be erased before any of it is written: no half-done refusal.
  for (std::size_t i = 0; i < length; ++i) {
    if (config_.flash[offset + i] != 0xFF) return fail(kStoreErrorNotErased);
  }
  for (std::size_t done = 0; done < length; done += kProgramUnitBytes) {
    const std::uint32_t unit_offset = offset + static_cast<std::uint32_t>(done);
    std::memcpy(staging_, data + done, kProgramUnitBytes);
    const std::uint32_t sector = config_.first_sector + unit_offset / kSectorBytes;
    // The ROM takes addresses as 32-bit words (on the board every RAM address fits).
    const auto source = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(staging_));
    std::uint32_t command[5] = {iap::kCopyRamToFlash, config_.base_address + unit_offset, source,
                                static_cast<std::uint32_t>(kProgramUnitBytes), config_.cclk_khz};
    const std::uint32_t status = prepared_call(sector, command);
    if (status != iap::kSuccess) return fail(status);
    if (std::memcmp(config_.flash + unit_offset, data + done, kProgramUnitBytes) != 0) {
      return fail(kStoreErrorVerify);
    }
  }
  last_error_ = 0;
  return true;
}

}  // namespace wimu::bsp::lpc1768
