// A simulated NOR flash behind bsp::NvStore, for the settings store's tests and the simulated
// unit. It keeps the flash contract strictly: erase sets a whole sector to 0xFF; program()
// takes whole, aligned program units and refuses (changing nothing) any unit that is not
// fully erased, as the LPC17xx flash (with its ECC) does. A power cut can be armed to stop
// an erase or a program after any byte: the bytes before it are done, the ones after are not,
// and (CutEffect::torn) the byte being written when the power went holds a mix of its old and
// new bits. After a cut every call fails until restore_power() (the unit rebooting).
//
// With a clock attached (attach_clock()), an erase or a program also takes the time the
// LPC1768 needs for it, by moving the clock forward inside the call: the IAP routines run from
// the boot ROM with interrupts masked and flash unreadable, so the CPU does nothing else until
// they return. The application then sees time jump as the real unit does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bsp/nv_store.hpp"
#include "hostsim/virtual_clock.hpp"

namespace wimu::hostsim {

// LPC1768 datasheet (rev 9.x, table "Flash characteristics"): sector erase time t_er 95..105 ms
// (100 ms typical), programming time t_prog 0.95..1.05 ms for a 256-byte block. UM10360
// section 32.6 gives the same figures for the IAP erase and copy-RAM-to-flash commands. The
// maxima are used: a stall the unit survives at the maximum it survives at the typical value.
struct SimFlashTiming {
  std::uint32_t sector_erase_us = 105000;
  std::uint32_t program_us_per_256_bytes = 1050;
};

struct SimFlashGeometry {
  std::size_t sector_bytes = 4096;      // LPC1768 sectors 0..15
  std::size_t sector_count = 2;
  std::size_t program_unit_bytes = 256;  // smallest IAP "copy RAM to flash"
};

enum class CutEffect : std::uint8_t {
  clean,  // the interrupted byte keeps its old value
  torn,   // the interrupted byte holds old and new bits mixed (alternate bits of each)
};

struct SimFlashCounters {
  std::uint32_t erases = 0;
  std::uint32_t programs = 0;
  std::uint32_t refused = 0;   // misaligned, out of bounds, not erased, or powered off
  std::uint32_t power_cuts = 0;
};

class SimFlash final : public bsp::NvStore {
 public:
  explicit SimFlash(const SimFlashGeometry& geometry = {});

  [[nodiscard]] std::size_t size_bytes() const override { return memory_.size(); }
  [[nodiscard]] std::size_t sector_size_bytes() const override { return geometry_.sector_bytes; }
  [[nodiscard]] std::size_t program_unit_bytes() const override {
    return geometry_.program_unit_bytes;
  }
  bool read(std::uint32_t offset, std::uint8_t* out, std::size_t length) override;
  bool erase_sector(std::uint32_t offset) override;
  bool program(std::uint32_t offset, const std::uint8_t* data, std::size_t length) override;

  // The power goes after `bytes` more bytes have been erased or programmed (0: the next byte
  // to be changed is not).
  void cut_power_after(std::size_t bytes, CutEffect effect = CutEffect::clean);
  void restore_power();  // also disarms a pending cut
  // From now on every erase and program moves `clock` (not owned; nullptr = none) forward by
  // the time it takes, as the CPU stalled in the IAP call would see it.
  void attach_clock(VirtualClock* clock, const SimFlashTiming& timing = {});
  // Time the erases and programs have stalled the attached clock, in total.
  [[nodiscard]] std::uint64_t stalled_us() const { return stalled_us_; }
  [[nodiscard]] bool powered() const { return powered_; }
  // Bytes erased or programmed since construction: how many cut points an operation has.
  [[nodiscard]] std::size_t bytes_written() const { return bytes_written_; }

  [[nodiscard]] const SimFlashCounters& counters() const { return counters_; }
  [[nodiscard]] const std::vector<std::uint8_t>& contents() const { return memory_; }
  // Direct access for tests that damage the flash (bit rot, a foreign image).
  [[nodiscard]] std::vector<std::uint8_t>& raw() { return memory_; }

 private:
  // Writes one byte of an erase or a program, unless the armed cut stops it. False: power cut.
  bool write_byte(std::size_t at, std::uint8_t value);
  bool refuse();
  void stall(std::uint64_t us);

  SimFlashGeometry geometry_;
  std::vector<std::uint8_t> memory_;
  bool powered_ = true;
  bool cut_armed_ = false;
  std::size_t cut_remaining_ = 0;
  CutEffect cut_effect_ = CutEffect::clean;
  std::size_t bytes_written_ = 0;
  SimFlashCounters counters_{};
  VirtualClock* clock_ = nullptr;
  SimFlashTiming timing_{};
  std::uint64_t stalled_us_ = 0;
};

}  // namespace wimu::hostsim
