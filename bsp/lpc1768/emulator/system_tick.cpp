#include "bsp/lpc1768/emulator/system_tick.hpp"

namespace wimu::lpc1768emu {

void SystemTick::reset() {
  ctrl_ = 0;
  load_ = 0;
  value_at_base_ = 0;
  base_ps_ = chip_.now_ps();
  count_flag_ = false;
}

std::uint32_t SystemTick::current_value() const {
  if (!running() || load_ == 0) return value_at_base_;
  const std::uint64_t elapsed = ps_to_cycles(chip_.now_ps() - base_ps_, chip_.cclk_hz());
  if (elapsed <= value_at_base_) return static_cast<std::uint32_t>(value_at_base_ - elapsed);
  // After reaching 0 the counter reloads LOAD on the next clock: a period of LOAD + 1.
  const std::uint64_t after = (elapsed - value_at_base_ - 1u) % (static_cast<std::uint64_t>(load_) + 1u);
  return static_cast<std::uint32_t>(load_ - after);
}

void SystemTick::rebase(std::uint32_t value) {
  value_at_base_ = value;
  base_ps_ = chip_.now_ps();
}

void SystemTick::on_clock_change() { rebase(current_value()); }

Picoseconds SystemTick::next_event_ps() const {
  if (!running() || load_ == 0) return kNever;
  // The wrap after the next time the counter passes 0.
  const std::uint64_t elapsed = ps_to_cycles(chip_.now_ps() - base_ps_, chip_.cclk_hz());
  std::uint64_t wrap = static_cast<std::uint64_t>(value_at_base_) + 1u;
  if (elapsed >= wrap) {
    const std::uint64_t period = static_cast<std::uint64_t>(load_) + 1u;
    wrap += ((elapsed - wrap) / period + 1u) * period;
  }
  return base_ps_ + cycles_to_ps(wrap, chip_.cclk_hz()) + 1u;
}

bool SystemTick::advance_to(Picoseconds now_ps) {
  if (!running() || load_ == 0) return false;
  const std::uint64_t elapsed = ps_to_cycles(now_ps - base_ps_, chip_.cclk_hz());
  if (elapsed <= value_at_base_) return false;
  rebase(current_value());
  count_flag_ = true;
  return (ctrl_ & 2u) != 0;
}

std::uint32_t SystemTick::read(std::uint32_t offset) {
  switch (offset) {
    case 0x0: {
      const std::uint32_t v = ctrl_ | (count_flag_ ? 1u << 16 : 0u);
      count_flag_ = false;  // COUNTFLAG clears on read
      return v;
    }
    case 0x4: return load_;
    case 0x8: return current_value();
    case 0xC: return 0x000F423Fu;  // STCALIB: 10 ms at 100 MHz is 999'999 (UM10360 23.6.4)
    default: return 0;
  }
}

void SystemTick::write(std::uint32_t offset, std::uint32_t value) {
  switch (offset) {
    case 0x0:
      if ((value & 1u) != 0 && (value & 4u) == 0) {
        chip_.fail("SysTick on the external STCLK (CLKSOURCE = 0) is not modelled", 0xE000E010u);
        return;
      }
      rebase(current_value());
      ctrl_ = value & 7u;
      break;
    case 0x4: load_ = value & 0x00FFFFFFu; break;
    case 0x8:  // any write clears the counter and COUNTFLAG; it reloads on the next clock
      count_flag_ = false;
      rebase(0);
      break;
    default: break;
  }
  chip_.peripheral_changed();
}

}  // namespace wimu::lpc1768emu
