// The pin connect block (UM10360 chapter 8, base 0x4002C000): PINSEL0..10, PINMODE0..9,
// PINMODE_OD0..4, I2CPADCFG, stored as written. Peripherals ask it whether their pins are
// connected (a UART or I2C used on pins left as GPIO sends nothing) and whether the I2C pads
// are open drain.
#pragma once

#include <cstdint>

#include "bsp/lpc1768/emulator/peripheral.hpp"

namespace wimu::lpc1768emu {

class PinConnect final : public Peripheral {
 public:
  static constexpr std::uint32_t kBase = 0x4002C000u;

  explicit PinConnect(ChipContext& chip) : chip_(chip) { reset(); }

  [[nodiscard]] const char* name() const override { return "PINCON"; }
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  void reset() override;

  // PINSEL function (0 = GPIO) of Pport.pin.
  [[nodiscard]] std::uint32_t function(std::uint32_t port, std::uint32_t pin) const;
  [[nodiscard]] bool open_drain(std::uint32_t port, std::uint32_t pin) const;

 private:
  ChipContext& chip_;
  std::uint32_t pinsel_[11] = {};
  std::uint32_t pinmode_[10] = {};
  std::uint32_t pinmode_od_[5] = {};
  std::uint32_t i2cpadcfg_ = 0;
};

}  // namespace wimu::lpc1768emu
