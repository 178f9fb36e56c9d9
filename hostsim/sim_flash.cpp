#include "hostsim/sim_flash.hpp"

namespace wimu::hostsim {

SimFlash::SimFlash(const SimFlashGeometry& geometry)
    : geometry_(geometry), memory_(geometry.sector_bytes * geometry.sector_count, 0xFF) {}

bool SimFlash::refuse() {
  ++counters_.refused;
  return false;
}

bool SimFlash::read(std::uint32_t offset, std::uint8_t* out, std::size_t length) {
  if (!powered_ || out == nullptr || offset > memory_.size() || length > memory_.size() - offset) {
    return refuse();
  }
  for (std::size_t i = 0; i < length; ++i) {
    out[i] = memory_[offset + i];
  }
  return true;
}

bool SimFlash::write_byte(std::size_t at, std::uint8_t value) {
  if (cut_armed_ && cut_remaining_ == 0) {
    if (cut_effect_ == CutEffect::torn) {
      // Half the bits have switched: the even bits from the new value, the odd from the old.
      memory_[at] = static_cast<std::uint8_t>((value & 0x55u) | (memory_[at] & 0xAAu));
    }
    cut_armed_ = false;
    powered_ = false;
    ++counters_.power_cuts;
    return false;
  }
  if (cut_armed_) {
    --cut_remaining_;
  }
  memory_[at] = value;
  ++bytes_written_;
  return true;
}

void SimFlash::attach_clock(VirtualClock* clock, const SimFlashTiming& timing) {
  clock_ = clock;
  timing_ = timing;
}

void SimFlash::stall(std::uint64_t us) {
  if (clock_ == nullptr) return;
  clock_->advance_by(us);
  stalled_us_ += us;
}

bool SimFlash::erase_sector(std::uint32_t offset) {
  if (!powered_ || offset % geometry_.sector_bytes != 0 || offset >= memory_.size()) {
    return refuse();
  }
  ++counters_.erases;
  stall(timing_.sector_erase_us);
  for (std::size_t i = 0; i < geometry_.sector_bytes; ++i) {
    if (!write_byte(offset + i, 0xFF)) {
      return false;
    }
  }
  return true;
}

bool SimFlash::program(std::uint32_t offset, const std::uint8_t* data, std::size_t length) {
  const std::size_t unit = geometry_.program_unit_bytes;
  if (!powered_ || data == nullptr || length == 0 || offset % unit != 0 || length % unit != 0 ||
      offset > memory_.size() || length > memory_.size() - offset) {
    return refuse();
  }
  for (std::size_t i = 0; i < length; ++i) {
    if (memory_[offset + i] != 0xFF) {
      return refuse();  // a unit that is not erased cannot be programmed again
    }
  }
  ++counters_.programs;
  // The ROM programs in blocks of 256 bytes (a larger copy is several blocks back to back).
  stall(std::uint64_t{timing_.program_us_per_256_bytes} * ((length + 255u) / 256u));
  for (std::size_t i = 0; i < length; ++i) {
    if (!write_byte(offset + i, data[i])) {
      return false;
    }
  }
  return true;
}

void SimFlash::cut_power_after(std::size_t bytes, CutEffect effect) {
  cut_armed_ = true;
  cut_remaining_ = bytes;
  cut_effect_ = effect;
}

void SimFlash::restore_power() {
  powered_ = true;
  cut_armed_ = false;
}

}  // namespace wimu::hostsim
