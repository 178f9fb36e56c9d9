// The boot ROM's IAP entry (UM10360 chapter 32; entry 0x1FFF1FF1, Thumb) over flash held as
// bytes. The board maps a `bx lr` at the entry; executing it runs call() first:
//   50 prepare sectors, 51 copy RAM to flash (256/512/1024/4096 bytes, 256-byte aligned
//   destination, word-aligned RAM source), 52 erase sectors, 53 blank check, 54 read part id,
// with the status codes of table 575 (sector not prepared, address and count errors, ...).
// Erase and program stall the CPU for the LPC1769/68/67/66/65/64/63 datasheet's typical
// t_er = 100 ms (sector or consecutive sectors) and t_prog = 1 ms (per 256 bytes); the
// peripherals keep running meanwhile.
// Failures: any other command; the CCLK parameter differs from the real CCLK (the ROM times
// the flash from it); erase or program with interrupts unmasked (flash cannot be read while
// it is written: a handler in flash would be fetched, 32.3.2); programming a 16-byte flash
// line that is not erased (the flash ECC, 32.3.1). The ROM's own RAM use is made visible: it
// overwrites the top 32 bytes of local SRAM (32.3.2.8) and the 128 bytes below the caller's SP.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "bsp/lpc1768/emulator/peripheral.hpp"

namespace wimu::lpc1768emu {

// Reads and writes emulated memory (SRAM and flash), whatever the access permissions.
class MemoryBus {
 public:
  virtual ~MemoryBus() = default;
  virtual bool read(std::uint32_t address, std::uint8_t* out, std::size_t length) = 0;
  virtual bool write(std::uint32_t address, const std::uint8_t* data, std::size_t length) = 0;
};

struct IapTimings {
  Picoseconds erase_ps = 100'000 * kPsPerMicrosecond;
  Picoseconds program_256_bytes_ps = 1'000 * kPsPerMicrosecond;
};

struct IapCounters {
  std::uint32_t calls = 0;
  std::uint32_t erases = 0;
  std::uint32_t programs = 0;
  Picoseconds stalled_ps = 0;
};

class IapRom {
 public:
  static constexpr std::uint32_t kRomBase = 0x1FFF0000u;
  static constexpr std::uint32_t kRomBytes = 0x2000u;
  static constexpr std::uint32_t kEntry = 0x1FFF1FF0u;  // the Thumb bit cleared
  static constexpr std::uint32_t kFlashBytes = 512u * 1024u;
  static constexpr std::uint32_t kPartIdLpc1768 = 0x26013F37u;

  IapRom(ChipContext& chip, MemoryBus& memory, const IapTimings& timings = {})
      : chip_(chip), memory_(memory), timings_(timings) {}

  // The call with r0 = command table, r1 = result table, the caller's SP and LR. Returns how
  // long the CPU stalls.
  Picoseconds call(std::uint32_t command_address, std::uint32_t result_address, std::uint32_t sp,
                   std::uint32_t lr);
  void reset() { prepared_.fill(false); }
  [[nodiscard]] const IapCounters& counters() const { return counters_; }

  [[nodiscard]] static bool sector_of(std::uint32_t address, std::uint32_t& sector);
  [[nodiscard]] static std::uint32_t sector_start(std::uint32_t sector);
  [[nodiscard]] static std::uint32_t sector_bytes(std::uint32_t sector);

 private:
  std::uint32_t prepare(const std::uint32_t* p);
  std::uint32_t copy(const std::uint32_t* p, Picoseconds& stall, std::uint32_t lr);
  std::uint32_t erase(const std::uint32_t* p, Picoseconds& stall, std::uint32_t lr);
  std::uint32_t blank_check(const std::uint32_t* p, std::uint32_t* result);
  bool check_cclk(std::uint32_t khz, std::uint32_t lr);
  bool check_masked(std::uint32_t lr);
  void scribble(std::uint32_t address, std::size_t length);

  ChipContext& chip_;
  MemoryBus& memory_;
  IapTimings timings_;
  std::array<bool, 30> prepared_{};
  IapCounters counters_{};
  std::uint32_t scribble_state_ = 0x2545F491u;
};

}  // namespace wimu::lpc1768emu
