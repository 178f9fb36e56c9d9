#include "bsp/mps2-an385/cmsdk_timer_clock.hpp"

namespace wimu::bsp::mps2 {
namespace {
constexpr std::uint32_t kCtrlEnable = 1u << 0;
constexpr std::uint32_t kCtrlInterruptEnable = 1u << 3;
constexpr std::uint32_t kIntPending = 1u << 0;
// NVIC interrupt set-enable register 0 (ARMv7-M ARM, B3.4).
volatile std::uint32_t& nvic_iser0() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000E100u);
}
}  // namespace

void CmsdkTimerClock::begin() {
  registers_.ctrl = 0;
  registers_.reload = kReloadTicks;
  registers_.value = kReloadTicks;
  registers_.intstatus = kIntPending;
  seconds_ = 0;
  nvic_iser0() = 1u << kTimer0Irq;
  registers_.ctrl = kCtrlEnable | kCtrlInterruptEnable;
}

void CmsdkTimerClock::on_interrupt() {
  registers_.intstatus = kIntPending;
  seconds_ = seconds_ + 1u;
}

std::uint32_t CmsdkTimerClock::now_us() const {
  std::uint32_t seconds = 0;
  std::uint32_t value = 0;
  bool pending = false;
  // Re-read until the second count is stable around the counter read, so an interrupt that
  // lands in between cannot pair a new second with an old count.
  do {
    seconds = seconds_;
    value = registers_.value;
    pending = (registers_.intstatus & kIntPending) != 0;
  } while (seconds != seconds_);
  // With interrupts masked the wrap may have happened but not been counted yet: a pending flag
  // with a counter in its first half-second means the count already belongs to the next second.
  if (pending && value > kReloadTicks / 2u) {
    seconds += 1u;
  }
  const std::uint32_t elapsed_ticks = kReloadTicks - value;
  return seconds * 1000000u + elapsed_ticks / kTicksPerUs;
}

}  // namespace wimu::bsp::mps2
