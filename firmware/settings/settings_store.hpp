// Two-slot settings store over bsp::NvStore. Slot 0 is the store's first sector, slot 1 its
// second. Each save writes a complete record (settings_record.hpp) with the next sequence
// number into the slot that does NOT hold the newest good record (the older or the bad one):
// erase that sector, program the record, read it back. Whatever a power cut interrupts
// (any byte of the erase or of the program), the other slot still holds the last good
// settings, and the interrupted slot fails its CRC or still reads as the new record. Loading
// takes the valid record with the newest sequence (wrap-safe comparison), or the defaults,
// flagged as such, when neither slot is valid.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/nv_store.hpp"
#include "firmware/settings/settings.hpp"

namespace wimu::fw::settings {

enum class StoreStatus : std::uint8_t {
  ok = 0,
  unsupported_geometry = 1,  // fewer than two sectors, or a program unit above 256 bytes
  read_failed = 2,
  erase_failed = 3,
  program_failed = 4,
  verify_failed = 5,         // the record read back differs from what was written
  invalid_settings = 6,      // save(): a value fails check_settings(); nothing written
};

[[nodiscard]] const char* to_string(StoreStatus status);

struct LoadResult {
  Settings settings{};
  SettingsSource source = SettingsSource::defaults;
  std::uint32_t sequence = 0;       // of the record loaded (0 with defaults)
  std::uint8_t valid_slots = 0;     // 0..2
  std::uint8_t bad_slots = 0;       // slots that are neither erased nor valid (count as errors)
  StoreStatus status = StoreStatus::ok;  // read_failed / unsupported_geometry: defaults used
};

class SettingsStore {
 public:
  static constexpr std::size_t kMaxProgramUnitBytes = 256;

  explicit SettingsStore(bsp::NvStore& store) : store_(store) {}
  SettingsStore(const SettingsStore&) = delete;
  SettingsStore& operator=(const SettingsStore&) = delete;

  // Never fails: with no valid record the result holds the defaults (source = defaults).
  LoadResult load();
  // Writes `settings` as the newest record. On any failure the previous newest record is
  // still intact and is what load() returns.
  StoreStatus save(const Settings& settings);

 private:
  struct Slot {
    bool valid = false;
    bool erased = false;
    std::uint32_t sequence = 0;
    Settings settings{};
  };
  [[nodiscard]] bool geometry_ok() const;
  bool scan(std::uint32_t slot, Slot& out);
  [[nodiscard]] std::uint32_t slot_offset(std::uint32_t slot) const;

  bsp::NvStore& store_;
  std::uint8_t unit_[kMaxProgramUnitBytes] = {};
};

}  // namespace wimu::fw::settings
