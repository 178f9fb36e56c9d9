// The fast GPIO ports 0..4 (UM10360 chapter 9, base 0x2009C000, one 0x20-byte block a port,
// PCONP bit 15): FIODIR, FIOMASK, FIOPIN, FIOSET, FIOCLR. A pin reads its output latch when it
// is an output, else the line: high (pull-up or the bus pull-ups) unless something outside
// holds it low. The two I2C2 lines (P0.10 SDA, P0.11 SCL) are open-drain wires: the
// board's GPIO bus recovery drives them low with FIODIR and the emulated bus (i2c2.hpp) may
// hold SDA low (a stuck slave).
#pragma once

#include <cstdint>
#include <functional>
#include <utility>

#include "bsp/lpc1768/emulator/peripheral.hpp"

namespace wimu::lpc1768emu {

class PinConnect;

class GpioPorts final : public Peripheral {
 public:
  static constexpr std::uint32_t kBase = 0x2009C000u;
  static constexpr std::uint32_t kPconpBit = 1u << 15;
  static constexpr std::uint32_t kSdaPin = 10;  // P0.10 SDA2
  static constexpr std::uint32_t kSclPin = 11;  // P0.11 SCL2

  GpioPorts(ChipContext& chip, const PinConnect& pins) : chip_(chip), pins_(pins) { reset(); }

  [[nodiscard]] const char* name() const override { return "GPIO"; }
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  void reset() override;

  // Called with (port, pin, level) when a GPIO output changes (the LED, bus-recovery clocks).
  void set_output_observer(std::function<void(std::uint32_t, std::uint32_t, bool)> observer) {
    observer_ = std::move(observer);
  }
  // Asked at every read of P0.10: whether something on the bus holds SDA low.
  void set_sda_hold(std::function<bool()> held_low) { sda_held_low_ = std::move(held_low); }
  // Whether the GPIO side drives P0.pin low (pin as GPIO output at 0).
  [[nodiscard]] bool drives_low(std::uint32_t port, std::uint32_t pin) const;
  [[nodiscard]] bool line_high(std::uint32_t port, std::uint32_t pin) const;

 private:
  void set_latch(std::uint32_t port, std::uint32_t value);

  ChipContext& chip_;
  const PinConnect& pins_;
  std::uint32_t dir_[5] = {};
  std::uint32_t mask_[5] = {};
  std::uint32_t latch_[5] = {};
  std::function<bool()> sda_held_low_;
  std::function<void(std::uint32_t, std::uint32_t, bool)> observer_;
};

}  // namespace wimu::lpc1768emu
