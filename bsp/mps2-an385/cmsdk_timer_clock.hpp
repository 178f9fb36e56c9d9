// The board's microsecond clock on CMSDK APB timer 0 (0x40000000, IRQ 8), clocked at PCLK
// (25 MHz in QEMU's mps2-an385). The timer is 32 bits but counts PCLK ticks, so it wraps every
// 171.8 s, not every 2^32 us as bsp::Clock promises; it is therefore run as a 1 s period whose
// interrupt counts seconds, and now_us() = seconds * 10^6 + elapsed ticks / 25, computed modulo
// 2^32 so that it wraps exactly where the contract says.
#pragma once

#include <cstdint>

#include "bsp/clock.hpp"

namespace wimu::bsp::mps2 {

// ARM CMSDK APB timer register block (CMSDK TRM; QEMU hw/timer/cmsdk-apb-timer.c).
struct CmsdkTimerRegisters {
  volatile std::uint32_t ctrl;       // 0x00: bit 0 enable, bit 3 interrupt enable
  volatile std::uint32_t value;      // 0x04: counts down to 0, then reloads
  volatile std::uint32_t reload;     // 0x08
  volatile std::uint32_t intstatus;  // 0x0C: bit 0 set at each wrap; write 1 to clear
};

inline constexpr std::uintptr_t kTimer0Base = 0x40000000u;
inline constexpr std::uint32_t kTimer0Irq = 8;
inline constexpr std::uint32_t kPclkHz = 25000000u;

class CmsdkTimerClock final : public Clock {
 public:
  static constexpr std::uint32_t kTicksPerUs = kPclkHz / 1000000u;
  static constexpr std::uint32_t kReloadTicks = kPclkHz - 1u;  // one interrupt a second

  explicit CmsdkTimerClock(CmsdkTimerRegisters& registers) : registers_(registers) {}

  // Starts the timer and enables its interrupt in the NVIC.
  void begin();
  // Called from TIMER0_IRQHandler.
  void on_interrupt();

  [[nodiscard]] std::uint32_t now_us() const override;

 private:
  CmsdkTimerRegisters& registers_;
  volatile std::uint32_t seconds_ = 0;
};

}  // namespace wimu::bsp::mps2
