#include "bsp/lpc1768/emulator/iap_rom.hpp"

#include <string>

namespace wimu::lpc1768emu {
namespace {

constexpr std::uint32_t kSuccess = 0;
constexpr std::uint32_t kSrcAddrError = 2;
constexpr std::uint32_t kDstAddrError = 3;
constexpr std::uint32_t kSrcAddrNotMapped = 4;
constexpr std::uint32_t kDstAddrNotMapped = 5;
constexpr std::uint32_t kCountError = 6;
constexpr std::uint32_t kInvalidSector = 7;
constexpr std::uint32_t kSectorNotBlank = 8;
constexpr std::uint32_t kSectorNotPrepared = 9;
constexpr std::uint32_t kSectorCount = 30;
constexpr std::uint32_t kEccLineBytes = 16;

bool in_sram(std::uint32_t address, std::uint32_t length) {
  const auto end = static_cast<std::uint64_t>(address) + length;
  return (address >= 0x10000000u && end <= 0x10008000u) ||
         (address >= 0x2007C000u && end <= 0x20084000u);
}

}  // namespace

std::uint32_t IapRom::sector_start(std::uint32_t sector) {
  return sector < 16 ? sector * 0x1000u : 0x10000u + (sector - 16u) * 0x8000u;
}

std::uint32_t IapRom::sector_bytes(std::uint32_t sector) { return sector < 16 ? 0x1000u : 0x8000u; }

bool IapRom::sector_of(std::uint32_t address, std::uint32_t& sector) {
  if (address >= kFlashBytes) return false;
  sector = address < 0x10000u ? address / 0x1000u : 16u + (address - 0x10000u) / 0x8000u;
  return true;
}

void IapRom::scribble(std::uint32_t address, std::size_t length) {
  std::vector<std::uint8_t> noise(length);
  for (auto& b : noise) {
    scribble_state_ ^= scribble_state_ << 13;
    scribble_state_ ^= scribble_state_ >> 17;
    scribble_state_ ^= scribble_state_ << 5;
    b = static_cast<std::uint8_t>(scribble_state_);
  }
  (void)memory_.write(address, noise.data(), noise.size());
}

bool IapRom::check_cclk(std::uint32_t khz, std::uint32_t lr) {
  const std::uint32_t actual = chip_.cclk_hz() / 1000u;
  if (khz != actual) {
    chip_.fail("IAP called with CCLK " + std::to_string(khz) + " kHz, the CPU runs at " +
                   std::to_string(actual) + " kHz (UM10360 32.8: the ROM times the flash from it)",
               lr);
    return false;
  }
  return true;
}

bool IapRom::check_masked(std::uint32_t lr) {
  if (!chip_.interrupts_masked()) {
    chip_.fail("IAP erase/program with interrupts unmasked: flash is unreadable meanwhile and "
               "the handlers run from flash (UM10360 32.3.2)",
               lr);
    return false;
  }
  return true;
}

std::uint32_t IapRom::prepare(const std::uint32_t* p) {
  if (p[1] < p[0] || p[1] >= kSectorCount) return kInvalidSector;
  for (std::uint32_t s = p[0]; s <= p[1]; ++s) prepared_[s] = true;
  return kSuccess;
}

std::uint32_t IapRom::erase(const std::uint32_t* p, Picoseconds& stall, std::uint32_t lr) {
  if (p[1] < p[0] || p[1] >= kSectorCount) return kInvalidSector;
  if (!check_cclk(p[2], lr) || !check_masked(lr)) return kSuccess;
  for (std::uint32_t s = p[0]; s <= p[1]; ++s) {
    if (!prepared_[s]) return kSectorNotPrepared;
  }
  for (std::uint32_t s = p[0]; s <= p[1]; ++s) {
    const std::vector<std::uint8_t> blank(sector_bytes(s), 0xFF);
    (void)memory_.write(sector_start(s), blank.data(), blank.size());
    prepared_[s] = false;
  }
  ++counters_.erases;
  stall = timings_.erase_ps;
  return kSuccess;
}

std::uint32_t IapRom::copy(const std::uint32_t* p, Picoseconds& stall, std::uint32_t lr) {
  const std::uint32_t dst = p[0];
  const std::uint32_t src = p[1];
  const std::uint32_t count = p[2];
  if (dst % 256u != 0) return kDstAddrError;
  if (src % 4u != 0) return kSrcAddrError;
  if (count != 256 && count != 512 && count != 1024 && count != 4096) return kCountError;
  if (!in_sram(src, count)) return kSrcAddrNotMapped;
  std::uint32_t first = 0;
  std::uint32_t last = 0;
  if (!sector_of(dst, first) || !sector_of(dst + count - 1u, last)) return kDstAddrNotMapped;
  if (!check_cclk(p[3], lr) || !check_masked(lr)) return kSuccess;
  for (std::uint32_t s = first; s <= last; ++s) {
    if (!prepared_[s]) return kSectorNotPrepared;
  }
  std::vector<std::uint8_t> data(count);
  std::vector<std::uint8_t> flash(count);
  (void)memory_.read(src, data.data(), count);
  (void)memory_.read(dst, flash.data(), count);
  for (std::uint32_t line = 0; line < count; line += kEccLineBytes) {
    bool erased = true;
    bool writes = false;
    for (std::uint32_t i = line; i < line + kEccLineBytes; ++i) {
      erased = erased && flash[i] == 0xFF;
      writes = writes || data[i] != 0xFF;
    }
    if (writes && !erased) {
      chip_.fail("IAP program over a flash line that is not erased (the ECC of 16-byte lines "
                 "allows one write after an erase, UM10360 32.3.1)",
                 dst + line);
      return kSuccess;
    }
  }
  for (std::uint32_t i = 0; i < count; ++i) flash[i] &= data[i];
  (void)memory_.write(dst, flash.data(), count);
  for (std::uint32_t s = first; s <= last; ++s) prepared_[s] = false;
  ++counters_.programs;
  stall = timings_.program_256_bytes_ps * (count / 256u);
  return kSuccess;
}

std::uint32_t IapRom::blank_check(const std::uint32_t* p, std::uint32_t* result) {
  if (p[1] < p[0] || p[1] >= kSectorCount) return kInvalidSector;
  for (std::uint32_t s = p[0]; s <= p[1]; ++s) {
    std::vector<std::uint8_t> bytes(sector_bytes(s));
    (void)memory_.read(sector_start(s), bytes.data(), bytes.size());
    for (std::uint32_t i = 0; i < bytes.size(); i += 4) {
      const std::uint32_t word = static_cast<std::uint32_t>(bytes[i]) | static_cast<std::uint32_t>(bytes[i + 1]) << 8 |
                                 static_cast<std::uint32_t>(bytes[i + 2]) << 16 | static_cast<std::uint32_t>(bytes[i + 3]) << 24;
      if (word != 0xFFFFFFFFu) {
        result[1] = sector_start(s) + i;
        result[2] = word;
        return kSectorNotBlank;
      }
    }
  }
  return kSuccess;
}

Picoseconds IapRom::call(std::uint32_t command_address, std::uint32_t result_address,
                         std::uint32_t sp, std::uint32_t lr) {
  ++counters_.calls;
  if (command_address % 4u != 0 || result_address % 4u != 0 || !in_sram(command_address, 20) ||
      !in_sram(result_address, 12)) {
    chip_.fail("IAP command or result table not word-aligned in SRAM", command_address);
    return 0;
  }
  std::uint8_t raw[20];
  (void)memory_.read(command_address, raw, sizeof raw);
  std::uint32_t p[5];
  for (int i = 0; i < 5; ++i) {
    p[i] = static_cast<std::uint32_t>(raw[4 * i]) | static_cast<std::uint32_t>(raw[4 * i + 1]) << 8 | static_cast<std::uint32_t>(raw[4 * i + 2]) << 16 |
           static_cast<std::uint32_t>(raw[4 * i + 3]) << 24;
  }
  std::uint32_t result[3] = {};
  std::size_t result_words = 1;
  Picoseconds stall = 0;
  switch (p[0]) {
    case 50: result[0] = prepare(p + 1); break;
    case 51: result[0] = copy(p + 1, stall, lr); break;
    case 52: result[0] = erase(p + 1, stall, lr); break;
    case 53:
      result[0] = blank_check(p + 1, result);
      result_words = result[0] == kSectorNotBlank ? 3 : 1;
      break;
    case 54:
      result[0] = kSuccess;
      result[1] = kPartIdLpc1768;
      result_words = 2;
      break;
    default:
      chip_.fail("IAP command " + std::to_string(p[0]) + " is not modelled", lr);
      return 0;
  }
  // The ROM's working RAM: the top 32 bytes of local SRAM and its stack below the caller's.
  scribble(0x10007FE0u, 32);
  if (sp >= 0x10000080u && sp <= 0x10008000u) scribble(sp - 128u, 128);
  std::uint8_t out[12];
  for (std::size_t i = 0; i < result_words; ++i) {
    for (std::size_t b = 0; b < 4; ++b) out[4 * i + b] = static_cast<std::uint8_t>(result[i] >> (8 * b));
  }
  (void)memory_.write(result_address, out, 4 * result_words);
  counters_.stalled_ps += stall;
  return stall;
}

}  // namespace wimu::lpc1768emu
