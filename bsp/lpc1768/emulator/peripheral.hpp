// One memory-mapped block of the emulated LPC1768 and what it may ask of the chip.
//
// Register accesses arrive as aligned 32-bit words (board.cpp refuses other widths for APB
// blocks, as the UM10360 register descriptions give word registers). A block that changes
// state by itself (a counter reaching its match, a byte finishing on the wire) reports when
// through next_event_ps(); the board calls advance_to() at or after that instant, never
// earlier than any access that depends on it.
#pragma once

#include <cstdint>
#include <string>

#include "bsp/lpc1768/emulator/emulated_time.hpp"

namespace wimu::lpc1768emu {

enum class ResetKind : std::uint8_t { power_on, watchdog, system_request, pin };

// The chip around a peripheral: time, clocks, power, failure.
class ChipContext {
 public:
  virtual ~ChipContext() = default;
  [[nodiscard]] virtual Picoseconds now_ps() const = 0;
  [[nodiscard]] virtual std::uint32_t cclk_hz() const = 0;
  // PCLK of the peripheral whose PCLKSELx field is (reg, shift) (UM10360 4.7.3).
  [[nodiscard]] virtual std::uint32_t pclk_hz(std::uint8_t reg, std::uint8_t shift) const = 0;
  // Whether the PCONP bits `mask` are all set (UM10360 table 46).
  [[nodiscard]] virtual bool powered(std::uint32_t mask) const = 0;
  // Ends the run: the image did something the manual forbids or the model does not know.
  virtual void fail(const std::string& what, std::uint32_t address) = 0;
  // A peripheral's next event or interrupt line changed: the board re-reads them.
  virtual void peripheral_changed() = 0;
  virtual void request_reset(ResetKind kind) = 0;
  // About to change CCLK or a PCLK divider: counters account for the time so far at the old
  // rate (every peripheral's on_clock_change()).
  virtual void clocks_changing() = 0;
  // PRIMASK as the core has it now.
  [[nodiscard]] virtual bool interrupts_masked() const = 0;
};

class Peripheral {
 public:
  virtual ~Peripheral() = default;
  [[nodiscard]] virtual const char* name() const = 0;
  virtual std::uint32_t read(std::uint32_t offset) = 0;
  virtual void write(std::uint32_t offset, std::uint32_t value) = 0;
  // The chip's reset (any kind): registers to their UM10360 reset values.
  virtual void reset() = 0;
  [[nodiscard]] virtual Picoseconds next_event_ps() const { return kNever; }
  virtual void advance_to(Picoseconds /*now_ps*/) {}
  // The block's interrupt request line to the NVIC (level).
  [[nodiscard]] virtual bool irq_asserted() const { return false; }
  // CCLK or a PCLK divider changed: counters rebase on the new rate.
  virtual void on_clock_change() {}

 protected:
  Peripheral() = default;
  Peripheral(const Peripheral&) = default;
  Peripheral& operator=(const Peripheral&) = default;
};

}  // namespace wimu::lpc1768emu
