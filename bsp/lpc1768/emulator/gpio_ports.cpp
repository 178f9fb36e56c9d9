#include "bsp/lpc1768/emulator/gpio_ports.hpp"

#include "bsp/lpc1768/emulator/pin_connect.hpp"

namespace wimu::lpc1768emu {

void GpioPorts::reset() {
  for (std::uint32_t p = 0; p < 5; ++p) dir_[p] = mask_[p] = latch_[p] = 0;
}

bool GpioPorts::drives_low(std::uint32_t port, std::uint32_t pin) const {
  return pins_.function(port, pin) == 0 && ((dir_[port] >> pin) & 1u) != 0 &&
         ((latch_[port] >> pin) & 1u) == 0;
}

bool GpioPorts::line_high(std::uint32_t port, std::uint32_t pin) const {
  if (drives_low(port, pin)) return false;
  if (port == 0 && pin == kSdaPin && sda_held_low_ && sda_held_low_()) return false;
  if (((dir_[port] >> pin) & 1u) != 0 && !(port == 0 && (pin == kSdaPin || pin == kSclPin))) {
    return ((latch_[port] >> pin) & 1u) != 0;
  }
  return true;  // pulled up
}

void GpioPorts::set_latch(std::uint32_t port, std::uint32_t value) {
  const std::uint32_t changed = (latch_[port] ^ value) & dir_[port];
  latch_[port] = value;
  if (!observer_) return;
  for (std::uint32_t pin = 0; pin < 32; ++pin) {
    if (((changed >> pin) & 1u) != 0) observer_(port, pin, ((value >> pin) & 1u) != 0);
  }
}

std::uint32_t GpioPorts::read(std::uint32_t offset) {
  const std::uint32_t port = offset / 0x20u;
  const std::uint32_t reg = offset % 0x20u;
  if (port > 4) {
    chip_.fail("GPIO: no port at this address", kBase + offset);
    return 0;
  }
  switch (reg) {
    case 0x00: return dir_[port];
    case 0x10: return mask_[port];
    case 0x14: {
      std::uint32_t v = 0;
      for (std::uint32_t pin = 0; pin < 32; ++pin) {
        if (line_high(port, pin)) v |= 1u << pin;
      }
      return v & ~mask_[port];
    }
    case 0x18: return latch_[port];
    default:
      chip_.fail("GPIO: read of a register the port does not have", kBase + offset);
      return 0;
  }
}

void GpioPorts::write(std::uint32_t offset, std::uint32_t value) {
  const std::uint32_t port = offset / 0x20u;
  const std::uint32_t reg = offset % 0x20u;
  if (port > 4) {
    chip_.fail("GPIO: no port at this address", kBase + offset);
    return;
  }
  const std::uint32_t writable = ~mask_[port];
  switch (reg) {
    case 0x00: {
      const std::uint32_t before = dir_[port];
      dir_[port] = value;
      if (observer_) {
        // An open-drain line changes level when its direction changes.
        for (std::uint32_t pin : {kSdaPin, kSclPin}) {
          if (port == 0 && (((before ^ value) >> pin) & 1u) != 0) observer_(port, pin, line_high(port, pin));
        }
      }
      break;
    }
    case 0x10: mask_[port] = value; break;
    case 0x14: set_latch(port, (latch_[port] & ~writable) | (value & writable)); break;
    case 0x18: set_latch(port, latch_[port] | (value & writable)); break;
    case 0x1C: set_latch(port, latch_[port] & ~(value & writable)); break;
    default:
      chip_.fail("GPIO: write to a register the port does not have", kBase + offset);
      break;
  }
}

}  // namespace wimu::lpc1768emu
