// LPC17xx pin connect block (UM10360 chapter 8, base 0x4002C000) and fast GPIO ports
// (chapter 9, base 0x2009C000, one 0x20-byte block per port).
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct PinConnectRegisters {
  volatile std::uint32_t pinsel[11];      // 0x00..0x28: 2 bits a pin, 16 pins a register
  std::uint32_t reserved0[5];
  volatile std::uint32_t pinmode[10];     // 0x40..0x64: 00 pull-up, 10 neither, 11 pull-down
  volatile std::uint32_t pinmode_od[5];   // 0x68..0x78: 1 = open drain, one bit a pin
  volatile std::uint32_t i2cpadcfg;       // 0x7C
};
static_assert(offsetof(PinConnectRegisters, pinmode) == 0x40);
static_assert(offsetof(PinConnectRegisters, pinmode_od) == 0x68);
static_assert(offsetof(PinConnectRegisters, i2cpadcfg) == 0x7C);

struct GpioPortRegisters {
  volatile std::uint32_t fiodir;  // 0x00 1 = output
  std::uint32_t reserved0[3];
  volatile std::uint32_t fiomask;  // 0x10
  volatile std::uint32_t fiopin;   // 0x14
  volatile std::uint32_t fioset;   // 0x18
  volatile std::uint32_t fioclr;   // 0x1C
};
static_assert(offsetof(GpioPortRegisters, fiopin) == 0x14);
static_assert(sizeof(GpioPortRegisters) == 0x20);

namespace pin {
inline constexpr std::uint32_t kModePullUp = 0u;
inline constexpr std::uint32_t kModeNeither = 2u;
}  // namespace pin

}  // namespace wimu::bsp::lpc1768
