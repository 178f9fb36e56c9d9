// LPC17xx timer/counter register block (UM10360 chapter 21; TIMER0 0x40004000,
// TIMER1 0x40008000, TIMER2 0x40090000, TIMER3 0x40094000).
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct TimerRegisters {
  volatile std::uint32_t ir;   // 0x00 interrupt flags, write 1 to clear
  volatile std::uint32_t tcr;  // 0x04 bit 0 enable, bit 1 reset
  volatile std::uint32_t tc;   // 0x08 timer counter
  volatile std::uint32_t pr;   // 0x0C prescale: TC counts every PR+1 PCLK cycles
  volatile std::uint32_t pc;   // 0x10
  volatile std::uint32_t mcr;  // 0x14 per match register: interrupt / reset / stop
  volatile std::uint32_t mr[4];  // 0x18..0x24
  volatile std::uint32_t ccr;  // 0x28
  volatile std::uint32_t cr[2];  // 0x2C, 0x30
  std::uint32_t reserved0[2];
  volatile std::uint32_t emr;  // 0x3C
  std::uint32_t reserved1[12];
  volatile std::uint32_t ctcr;  // 0x70
};
static_assert(offsetof(TimerRegisters, mr) == 0x18);
static_assert(offsetof(TimerRegisters, emr) == 0x3C);
static_assert(offsetof(TimerRegisters, ctcr) == 0x70);

namespace timer {
inline constexpr std::uint32_t kIrMr0 = 1u << 0;
inline constexpr std::uint32_t kTcrEnable = 1u << 0;
inline constexpr std::uint32_t kTcrReset = 1u << 1;
inline constexpr std::uint32_t kMcrMr0Interrupt = 1u << 0;
}  // namespace timer

}  // namespace wimu::bsp::lpc1768
