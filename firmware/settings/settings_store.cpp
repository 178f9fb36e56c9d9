#include "firmware/settings/settings_store.hpp"

#include "firmware/settings/settings_record.hpp"
#include "firmware/settings/settings_validation.hpp"

namespace wimu::fw::settings {

namespace {

// a is newer than b, with sequence numbers that may wrap (serial number arithmetic).
bool newer(std::uint32_t a, std::uint32_t b) { return static_cast<std::int32_t>(a - b) > 0; }

}  // namespace

const char* to_string(StoreStatus status) {
  switch (status) {
    case StoreStatus::ok:
      return "ok";
    case StoreStatus::unsupported_geometry:
      return "unsupported store geometry";
    case StoreStatus::read_failed:
      return "read failed";
    case StoreStatus::erase_failed:
      return "erase failed";
    case StoreStatus::program_failed:
      return "program failed";
    case StoreStatus::verify_failed:
      return "verify failed";
    case StoreStatus::invalid_settings:
      return "invalid settings";
  }
  return "invalid status";
}

bool SettingsStore::geometry_ok() const {
  const std::size_t unit = store_.program_unit_bytes();
  const std::size_t sector = store_.sector_size_bytes();
  return unit > 0 && unit <= kMaxProgramUnitBytes && sector >= kRecordBytes && sector >= unit &&
         sector % unit == 0 && store_.size_bytes() >= 2 * sector;
}

std::uint32_t SettingsStore::slot_offset(std::uint32_t slot) const {
  return static_cast<std::uint32_t>(slot * store_.sector_size_bytes());
}

bool SettingsStore::scan(std::uint32_t slot, Slot& out) {
  std::uint8_t record[kRecordBytes];
  if (!store_.read(slot_offset(slot), record, kRecordBytes)) {
    return false;
  }
  out = Slot{};
  out.erased = true;
  for (const std::uint8_t b : record) {
    out.erased = out.erased && b == 0xFF;
  }
  out.valid = read_record(record, out.settings, out.sequence);
  return true;
}

LoadResult SettingsStore::load() {
  LoadResult result;
  if (!geometry_ok()) {
    result.status = StoreStatus::unsupported_geometry;
    return result;
  }
  Slot slots[2];
  for (std::uint32_t i = 0; i < 2; ++i) {
    if (!scan(i, slots[i])) {
      result.status = StoreStatus::read_failed;
      return result;
    }
    if (slots[i].valid) {
      ++result.valid_slots;
    } else if (!slots[i].erased) {
      ++result.bad_slots;
    }
  }
  const Slot* best = nullptr;
  for (const Slot& slot : slots) {
    if (slot.valid && (best == nullptr || newer(slot.sequence, best->sequence))) {
      best = &slot;
    }
  }
  if (best != nullptr) {
    result.settings = best->settings;
    result.sequence = best->sequence;
    result.source = SettingsSource::stored;
  }
  return result;
}

StoreStatus SettingsStore::save(const Settings& settings) {
  if (check_settings(settings) != SettingStatus::ok) {
    return StoreStatus::invalid_settings;
  }
  if (!geometry_ok()) {
    return StoreStatus::unsupported_geometry;
  }
  // Read both slots again rather than trust what load() saw: the target must be the slot that
  // does not hold the newest good record as the flash is now.
  Slot slots[2];
  for (std::uint32_t i = 0; i < 2; ++i) {
    if (!scan(i, slots[i])) {
      return StoreStatus::read_failed;
    }
  }
  std::uint32_t newest = 0;
  bool any = false;
  std::uint32_t target = 0;
  if (slots[0].valid && (!slots[1].valid || !newer(slots[1].sequence, slots[0].sequence))) {
    newest = slots[0].sequence;
    any = true;
    target = 1;
  } else if (slots[1].valid) {
    newest = slots[1].sequence;
    any = true;
    target = 0;
  }
  const std::uint32_t sequence = any ? newest + 1u : 1u;

  std::uint8_t record[kRecordBytes];
  write_record(settings, sequence, record);
  const std::size_t unit = store_.program_unit_bytes();
  const std::size_t program_bytes = (kRecordBytes + unit - 1) / unit * unit;
  const std::uint32_t offset = slot_offset(target);
  if (!store_.erase_sector(offset)) {
    return StoreStatus::erase_failed;
  }
  // Program unit by unit through one unit-sized buffer, the record padded with 0xFF (erased).
  for (std::size_t done = 0; done < program_bytes; done += unit) {
    for (std::size_t i = 0; i < unit; ++i) {
      const std::size_t at = done + i;
      unit_[i] = at < kRecordBytes ? record[at] : 0xFF;
    }
    if (!store_.program(static_cast<std::uint32_t>(offset + done), unit_, unit)) {
      return StoreStatus::program_failed;
    }
  }
  std::uint8_t back[kRecordBytes];
  if (!store_.read(offset, back, kRecordBytes)) {
    return StoreStatus::read_failed;
  }
  for (std::size_t i = 0; i < kRecordBytes; ++i) {
    if (back[i] != record[i]) {
      return StoreStatus::verify_failed;
    }
  }
  return StoreStatus::ok;
}

}  // namespace wimu::fw::settings
