#include "bsp/lpc1768/emulator/pin_connect.hpp"

namespace wimu::lpc1768emu {

void PinConnect::reset() {
  for (auto& r : pinsel_) r = 0;
  for (auto& r : pinmode_) r = 0;  // pull-ups on every pin (table 86)
  for (auto& r : pinmode_od_) r = 0;
  i2cpadcfg_ = 0;
}

std::uint32_t PinConnect::function(std::uint32_t port, std::uint32_t pin) const {
  const std::uint32_t index = port * 2u + pin / 16u;
  return index < 11 ? (pinsel_[index] >> ((pin % 16u) * 2u)) & 3u : 0u;
}

bool PinConnect::open_drain(std::uint32_t port, std::uint32_t pin) const {
  return port < 5 && ((pinmode_od_[port] >> pin) & 1u) != 0;
}

std::uint32_t PinConnect::read(std::uint32_t offset) {
  if (offset < 0x2C) return pinsel_[offset / 4];
  if (offset >= 0x40 && offset < 0x68) return pinmode_[(offset - 0x40) / 4];
  if (offset >= 0x68 && offset < 0x7C) return pinmode_od_[(offset - 0x68) / 4];
  if (offset == 0x7C) return i2cpadcfg_;
  chip_.fail("PINCON: read of a register the block does not have", kBase + offset);
  return 0;
}

void PinConnect::write(std::uint32_t offset, std::uint32_t value) {
  if (offset < 0x2C) {
    pinsel_[offset / 4] = value;
  } else if (offset >= 0x40 && offset < 0x68) {
    pinmode_[(offset - 0x40) / 4] = value;
  } else if (offset >= 0x68 && offset < 0x7C) {
    pinmode_od_[(offset - 0x68) / 4] = value;
  } else if (offset == 0x7C) {
    i2cpadcfg_ = value;
  } else {
    chip_.fail("PINCON: write to a register the block does not have", kBase + offset);
  }
}

}  // namespace wimu::lpc1768emu
