#include "bsp/lpc1768/emulator/watchdog_timer.hpp"

namespace wimu::lpc1768emu {
namespace {
constexpr std::uint32_t kIrcHz = 4'000'000;
constexpr std::uint32_t kRtcHz = 32'768;
constexpr std::uint32_t kModEnable = 1u << 0;
constexpr std::uint32_t kModReset = 1u << 1;
constexpr std::uint32_t kModTimedOut = 1u << 2;
}  // namespace

void WatchdogTimer::reset() {
  wdmod_ = 0;
  wdtc_ = 0xFF;
  wdclksel_ = 0;
  running_ = false;
  feed_armed_ = false;
  timed_out_ = false;
  count_at_base_ = 0xFF;
  base_ps_ = chip_.now_ps();
  expires_ps_ = kNever;
}

std::uint32_t WatchdogTimer::wdclk_hz() const {
  switch (wdclksel_ & 3u) {
    case 1: return chip_.pclk_hz(0, 0);
    case 2: return kRtcHz;
    default: return kIrcHz;
  }
}

std::uint32_t WatchdogTimer::counter_now() const {
  if (!running_) return count_at_base_;
  const std::uint64_t ticks = ps_to_cycles(chip_.now_ps() - base_ps_, wdclk_hz() / 4u);
  return ticks >= count_at_base_ ? 0u : static_cast<std::uint32_t>(count_at_base_ - ticks);
}

void WatchdogTimer::restart(std::uint32_t count) {
  count_at_base_ = count;
  base_ps_ = chip_.now_ps();
  expires_ps_ = running_ ? base_ps_ + cycles_to_ps(count, wdclk_hz() / 4u) : kNever;
  chip_.peripheral_changed();
}

void WatchdogTimer::on_clock_change() {
  if ((wdclksel_ & 3u) == 1u) restart(counter_now());
}

void WatchdogTimer::advance_to(Picoseconds now_ps) {
  if (!running_ || now_ps < expires_ps_) return;
  if ((wdmod_ & kModReset) != 0) {
    chip_.request_reset(ResetKind::watchdog);
  }
  expires_ps_ = kNever;
}

std::uint32_t WatchdogTimer::read(std::uint32_t offset) {
  if (feed_armed_ && (wdmod_ & kModEnable) != 0) {
    chip_.request_reset(ResetKind::watchdog);  // UM10360 28.4.3: access between 0xAA and 0x55
    return 0;
  }
  switch (offset) {
    case 0x00: return wdmod_ | (timed_out_ ? kModTimedOut : 0u);
    case 0x04: return wdtc_;
    case 0x0C: return counter_now();
    case 0x10: return wdclksel_;
    default:
      chip_.fail("WDT: read of a register the block does not have (WDFEED is write-only)",
                 kBase + offset);
      return 0;
  }
}

void WatchdogTimer::write(std::uint32_t offset, std::uint32_t value) {
  if (offset == 0x08) {
    if (value == 0xAAu) {
      feed_armed_ = true;
      return;
    }
    if (value == 0x55u && feed_armed_) {
      feed_armed_ = false;
      ++feeds_;
      if ((wdmod_ & kModEnable) != 0) running_ = true;
      restart(wdtc_);
      return;
    }
    feed_armed_ = false;
    if ((wdmod_ & kModEnable) != 0) chip_.request_reset(ResetKind::watchdog);
    return;
  }
  if (feed_armed_ && (wdmod_ & kModEnable) != 0) {
    chip_.request_reset(ResetKind::watchdog);
    return;
  }
  feed_armed_ = false;
  switch (offset) {
    case 0x00:
      // WDEN and WDRESET can be set, not cleared, until the next reset (28.4.1).
      wdmod_ |= value & (kModEnable | kModReset);
      if ((value & kModTimedOut) == 0) timed_out_ = false;
      if ((wdmod_ & kModEnable) != 0 && (wdmod_ & kModReset) == 0) {
        chip_.fail("WDT: the watchdog interrupt (WDEN without WDRESET) is not modelled",
                   kBase + offset);
      }
      break;
    case 0x04: wdtc_ = value < 0xFFu ? 0xFFu : value; break;
    case 0x10:
      if ((wdclksel_ & (1u << 31)) == 0) wdclksel_ = value & 0x80000003u;  // WDLOCK
      break;
    default:
      chip_.fail("WDT: write to a register the block does not have", kBase + offset);
      break;
  }
}

}  // namespace wimu::lpc1768emu
