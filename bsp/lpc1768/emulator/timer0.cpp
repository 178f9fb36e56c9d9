#include "bsp/lpc1768/emulator/timer0.hpp"

namespace wimu::lpc1768emu {
namespace {
constexpr std::uint8_t kPclkReg = 0;
constexpr std::uint8_t kPclkShift = 2;
}  // namespace

void Timer0::reset() {
  ir_ = tcr_ = pr_ = mcr_ = ctcr_ = 0;
  for (auto& m : mr_) m = 0;
  tc_base_ = pc_base_ = 0;
  base_ps_ = chip_.now_ps();
  matched_up_to_ps_ = base_ps_;
}

std::uint64_t Timer0::pclk_ticks_since_base() const {
  if (!counting()) return 0;
  return ps_to_cycles(chip_.now_ps() - base_ps_, chip_.pclk_hz(kPclkReg, kPclkShift));
}

std::uint32_t Timer0::tc_now() const {
  const std::uint64_t ticks = pclk_ticks_since_base() + pc_base_;
  return static_cast<std::uint32_t>(tc_base_ + ticks / (static_cast<std::uint64_t>(pr_) + 1u));
}

void Timer0::rebase() {
  const std::uint64_t ticks = pclk_ticks_since_base() + pc_base_;
  const std::uint64_t per = static_cast<std::uint64_t>(pr_) + 1u;
  tc_base_ = static_cast<std::uint32_t>(tc_base_ + ticks / per);
  pc_base_ = static_cast<std::uint32_t>(ticks % per);
  // The base moves to the last PCLK edge, keeping the fraction of a tick.
  const std::uint32_t pclk = chip_.pclk_hz(kPclkReg, kPclkShift);
  if (counting()) {
    base_ps_ += cycles_to_ps(ps_to_cycles(chip_.now_ps() - base_ps_, pclk), pclk);
  } else {
    base_ps_ = chip_.now_ps();
  }
}

Picoseconds Timer0::time_of_count(std::uint32_t value) const {
  std::uint64_t counts = static_cast<std::uint32_t>(value - tc_base_);
  if (counts == 0) counts = 1ull << 32;
  const std::uint64_t per = static_cast<std::uint64_t>(pr_) + 1u;
  const std::uint64_t ticks = counts * per - pc_base_;
  return base_ps_ + cycles_to_ps(ticks, chip_.pclk_hz(kPclkReg, kPclkShift));
}

Picoseconds Timer0::next_event_ps() const {
  if (!counting()) return kNever;
  Picoseconds next = kNever;
  for (int m = 0; m < 4; ++m) {
    if ((mcr_ & (1u << (3 * m))) == 0) continue;
    Picoseconds t = time_of_count(mr_[m]);
    // Matches already flagged come round again after a full wrap of TC.
    while (t <= matched_up_to_ps_) {
      t += cycles_to_ps((1ull << 32) * (static_cast<std::uint64_t>(pr_) + 1u),
                        chip_.pclk_hz(kPclkReg, kPclkShift));
    }
    if (t < next) next = t;
  }
  return next;
}

void Timer0::advance_to(Picoseconds now_ps) {
  if (!counting()) return;
  for (int m = 0; m < 4; ++m) {
    if ((mcr_ & (1u << (3 * m))) == 0) continue;
    Picoseconds t = time_of_count(mr_[m]);
    while (t <= matched_up_to_ps_) {
      t += cycles_to_ps((1ull << 32) * (static_cast<std::uint64_t>(pr_) + 1u),
                        chip_.pclk_hz(kPclkReg, kPclkShift));
    }
    if (t <= now_ps) ir_ |= 1u << m;
  }
  matched_up_to_ps_ = now_ps;
}

std::uint32_t Timer0::read(std::uint32_t offset) {
  advance_to(chip_.now_ps());
  switch (offset) {
    case 0x00: return ir_;
    case 0x04: return tcr_;
    case 0x08: return tc_now();
    case 0x0C: return pr_;
    case 0x10: {
      const std::uint64_t ticks = pclk_ticks_since_base() + pc_base_;
      return static_cast<std::uint32_t>(ticks % (static_cast<std::uint64_t>(pr_) + 1u));
    }
    case 0x14: return mcr_;
    case 0x18: case 0x1C: case 0x20: case 0x24: return mr_[(offset - 0x18) / 4];
    case 0x28: case 0x2C: case 0x30: case 0x3C: return 0;
    case 0x70: return ctcr_;
    default:
      chip_.fail("TIMER0: read of a register the block does not have", kBase + offset);
      return 0;
  }
}

void Timer0::write(std::uint32_t offset, std::uint32_t value) {
  advance_to(chip_.now_ps());
  switch (offset) {
    case 0x00: ir_ &= ~(value & 0x3Fu); break;
    case 0x04:
      rebase();
      tcr_ = value & 3u;
      if ((tcr_ & 2u) != 0) {  // counter reset: TC and PC held at 0
        tc_base_ = 0;
        pc_base_ = 0;
      }
      base_ps_ = chip_.now_ps();
      matched_up_to_ps_ = base_ps_;
      break;
    case 0x08: rebase(); tc_base_ = value; matched_up_to_ps_ = chip_.now_ps(); break;
    case 0x0C: rebase(); pr_ = value; break;
    case 0x10: rebase(); pc_base_ = value; break;
    case 0x14:
      if ((value & 0x0DB6u) != 0) {
        chip_.fail("TIMER0: reset/stop on match is not modelled (MCR)", kBase + offset);
        return;
      }
      mcr_ = value & 0xFFFu;
      break;
    case 0x18: case 0x1C: case 0x20: case 0x24:
      mr_[(offset - 0x18) / 4] = value;
      matched_up_to_ps_ = chip_.now_ps();
      break;
    case 0x28: case 0x3C:
      if (value != 0) chip_.fail("TIMER0: capture and external match are not modelled", kBase + offset);
      break;
    case 0x70:
      if ((value & 3u) != 0) chip_.fail("TIMER0: counter mode (CTCR) is not modelled", kBase + offset);
      ctcr_ = value;
      break;
    default:
      chip_.fail("TIMER0: write to a register the block does not have", kBase + offset);
      return;
  }
  chip_.peripheral_changed();
}

}  // namespace wimu::lpc1768emu
