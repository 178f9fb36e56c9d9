// The firmware image as the emulator loads it: the PT_LOAD segments of a 32-bit little-endian
// ARM ELF at their load (physical) addresses, as a flash programmer writes them, and the
// function symbols (for the profile and for naming the PC in a failure).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace wimu::lpc1768emu {

struct ElfSegment {
  std::uint32_t load_address = 0;
  bool executable = false;
  std::vector<std::uint8_t> bytes;
};

struct ElfSymbol {
  std::string name;
  std::uint32_t address = 0;  // the Thumb bit cleared
  std::uint32_t size = 0;
};

class ElfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ElfImage {
  std::vector<ElfSegment> segments;
  std::vector<ElfSymbol> functions;  // sorted by address
  std::uint32_t entry = 0;

  // Throws ElfError naming the problem.
  static ElfImage load(const std::string& path);
  // The function containing `address`, or nullptr.
  [[nodiscard]] const ElfSymbol* function_at(std::uint32_t address) const;
  [[nodiscard]] const ElfSymbol* function_named(const std::string& name) const;
  // "name+0x12" or "0x000012ab".
  [[nodiscard]] std::string describe(std::uint32_t address) const;
};

}  // namespace wimu::lpc1768emu
