#include "bsp/lpc1768/emulator/nested_interrupts.hpp"

#include <string>

namespace wimu::lpc1768emu {
namespace {

constexpr std::uint32_t kCpuidLpc1768 = 0x412FC230u;  // Cortex-M3 r2p0 (UM10360 34.4.1)
constexpr std::uint32_t kPriorityMask = 0xF8u;        // 5 implemented bits (UM10360 6.5.11)

}  // namespace

void NestedInterrupts::reset() {
  pending_.fill(false);
  is_active_.fill(false);
  priority_.fill(0);
  irq_enabled_ = 0;
  depth_ = 0;
  vtor_ = 0;
  aircr_prigroup_ = 0;
  scr_ = 0;
  ccr_ = 0x200u;  // STKALIGN
  shcsr_enables_ = 0;
  cfsr_ = hfsr_ = mmfar_ = bfar_ = 0;
  tick_.reset();
  for (int e = 0; e < exception::kCount; ++e) {
    if (line_[static_cast<std::size_t>(e)]) pending_[static_cast<std::size_t>(e)] = true;
  }
}

int NestedInterrupts::group_priority(int raw) const {
  // PRIGROUP n: bits [n:0] are the subpriority (ARMv7-M B1.5.4).
  const int sub_bits = static_cast<int>(aircr_prigroup_) + 1;
  return (raw >> sub_bits) << sub_bits;
}

int NestedInterrupts::priority_of(int e) const {
  if (e == exception::kNmi) return -2;
  if (e == exception::kHardFault) return -1;
  return priority_[static_cast<std::size_t>(e)];
}

bool NestedInterrupts::enabled(int e) const {
  if (e >= exception::kFirstIrq) return ((irq_enabled_ >> (e - exception::kFirstIrq)) & 1u) != 0;
  switch (e) {
    case exception::kMemManage: return (shcsr_enables_ & (1u << 16)) != 0;
    case exception::kBusFault: return (shcsr_enables_ & (1u << 17)) != 0;
    case exception::kUsageFault: return (shcsr_enables_ & (1u << 18)) != 0;
    default: return true;
  }
}

int NestedInterrupts::execution_priority(bool primask) const {
  int p = kThreadPriority;
  for (int i = 0; i < depth_; ++i) {
    const int e = active_[static_cast<std::size_t>(i)];
    const int ep = e <= exception::kHardFault ? priority_of(e) : group_priority(priority_of(e));
    if (ep < p) p = ep;
  }
  if (primask && p > 0) p = 0;
  return p;
}

int NestedInterrupts::takeable(int execution_priority) const {
  int best = kNoException;
  int best_priority = kThreadPriority;
  for (int e = exception::kNmi; e < exception::kCount; ++e) {
    if (!pending_[static_cast<std::size_t>(e)] || !enabled(e)) continue;
    const int raw = priority_of(e);
    const int p = e <= exception::kHardFault ? raw : group_priority(raw);
    if (p >= execution_priority) continue;
    // Equal group priority: the lower raw priority, then the lower number (B1.5.4).
    if (best == kNoException || raw < best_priority) {
      best = e;
      best_priority = raw;
    }
  }
  return best;
}

void NestedInterrupts::set_irq_line(int irq, bool asserted) {
  const std::size_t e = static_cast<std::size_t>(exception::kFirstIrq) + static_cast<std::size_t>(irq);
  line_[e] = asserted;
  if (asserted && !is_active_[e]) pending_[e] = true;
}

void NestedInterrupts::set_pending(int e) { pending_[static_cast<std::size_t>(e)] = true; }

void NestedInterrupts::activate(int e) {
  const auto i = static_cast<std::size_t>(e);
  pending_[i] = false;
  is_active_[i] = true;
  active_[static_cast<std::size_t>(depth_++)] = e;
}

bool NestedInterrupts::deactivate(int e) {
  if (depth_ == 0 || active_[static_cast<std::size_t>(depth_ - 1)] != e) return false;
  --depth_;
  const auto i = static_cast<std::size_t>(e);
  is_active_[i] = false;
  if (line_[i]) pending_[i] = true;  // the source still requests it
  return true;
}

void NestedInterrupts::record_fault(std::uint32_t cfsr_bits, std::uint32_t bfar) {
  cfsr_ |= cfsr_bits;
  if ((cfsr_bits & (1u << 15)) != 0) bfar_ = bfar;
}

void NestedInterrupts::advance_to(Picoseconds now_ps) {
  if (tick_.advance_to(now_ps)) set_pending(exception::kSysTick);
}

std::uint32_t NestedInterrupts::read(std::uint32_t offset) {
  auto bits = [](const std::array<bool, exception::kCount>& a, int word) {
    std::uint32_t v = 0;
    for (int b = 0; b < 32; ++b) {
      const int e = exception::kFirstIrq + word * 32 + b;
      if (e < exception::kCount && a[static_cast<std::size_t>(e)]) v |= 1u << b;
    }
    return v;
  };
  if (offset >= 0x010 && offset < 0x020) return tick_.read(offset - 0x010);
  if (offset >= 0x100 && offset < 0x108) {
    return static_cast<std::uint32_t>(irq_enabled_ >> (32 * ((offset - 0x100) / 4)));
  }
  if (offset >= 0x180 && offset < 0x188) {
    return static_cast<std::uint32_t>(irq_enabled_ >> (32 * ((offset - 0x180) / 4)));
  }
  if (offset >= 0x200 && offset < 0x208) return bits(pending_, static_cast<int>(offset - 0x200) / 4);
  if (offset >= 0x280 && offset < 0x288) return bits(pending_, static_cast<int>(offset - 0x280) / 4);
  if (offset >= 0x300 && offset < 0x308) return bits(is_active_, static_cast<int>(offset - 0x300) / 4);
  if (offset >= 0x400 && offset < 0x424) {
    std::uint32_t v = 0;
    for (std::uint32_t b = 0; b < 4; ++b) {
      const auto e = static_cast<int>(exception::kFirstIrq + (offset - 0x400) + b);
      if (e < exception::kCount) v |= static_cast<std::uint32_t>(priority_[static_cast<std::size_t>(e)]) << (8 * b);
    }
    return v;
  }
  switch (offset) {
    case 0x004: return 1;  // ICTR: up to 64 interrupts
    case 0x008: return 0;  // ACTLR
    case 0xD00: return kCpuidLpc1768;
    case 0xD04: {
      std::uint32_t v = static_cast<std::uint32_t>(current_exception());
      int pending_best = takeable(kThreadPriority + 1);
      v |= static_cast<std::uint32_t>(pending_best) << 12;
      if (pending_[exception::kNmi]) v |= 1u << 31;
      if (pending_[exception::kPendSv]) v |= 1u << 28;
      if (pending_[exception::kSysTick]) v |= 1u << 26;
      if (depth_ > 1) v |= 0;  // RETTOBASE (bit 11) stays 0 when nested
      else if (depth_ == 1) v |= 1u << 11;
      return v;
    }
    case 0xD08: return vtor_;
    case 0xD0C: return 0xFA050000u | (aircr_prigroup_ << 8);
    case 0xD10: return scr_;
    case 0xD14: return ccr_;
    case 0xD18: case 0xD1C: case 0xD20: {
      std::uint32_t v = 0;
      for (std::uint32_t b = 0; b < 4; ++b) {
        const std::size_t e = std::size_t{4} + (offset - 0xD18) + b;
        v |= static_cast<std::uint32_t>(priority_[e]) << (8 * b);
      }
      return v;
    }
    case 0xD24: {
      std::uint32_t v = shcsr_enables_;
      if (is_active_[exception::kMemManage]) v |= 1u << 0;
      if (is_active_[exception::kBusFault]) v |= 1u << 1;
      if (is_active_[exception::kUsageFault]) v |= 1u << 3;
      if (is_active_[exception::kSvCall]) v |= 1u << 7;
      if (is_active_[exception::kPendSv]) v |= 1u << 10;
      if (is_active_[exception::kSysTick]) v |= 1u << 11;
      return v;
    }
    case 0xD28: return cfsr_;
    case 0xD2C: return hfsr_;
    case 0xD30: return 0;  // DFSR
    case 0xD34: return mmfar_;
    case 0xD38: return bfar_;
    case 0xD3C: return 0;  // AFSR
    default:
      chip_.fail("read of a system control space register the model does not know", kBase + offset);
      return 0;
  }
}

void NestedInterrupts::write_byte(std::uint32_t offset, std::uint8_t value) {
  if (offset >= 0x400 && offset < 0x423) {
    const std::size_t e = static_cast<std::size_t>(exception::kFirstIrq) + (offset - 0x400);
    if (e < exception::kCount) priority_[e] = static_cast<std::uint8_t>(value & kPriorityMask);
  } else if (offset >= 0xD18 && offset < 0xD24) {
    const std::size_t e = std::size_t{4} + (offset - 0xD18);
    priority_[e] = static_cast<std::uint8_t>(value & kPriorityMask);
  } else {
    chip_.fail("byte write to a system control space register that takes words", kBase + offset);
  }
  chip_.peripheral_changed();
}

void NestedInterrupts::write(std::uint32_t offset, std::uint32_t value) {
  auto for_bits = [&](std::uint32_t base, auto&& fn) {
    const int word = static_cast<int>(offset - base) / 4;
    for (int b = 0; b < 32; ++b) {
      const int e = exception::kFirstIrq + word * 32 + b;
      if (((value >> b) & 1u) != 0) {
        if (e >= exception::kCount) {
          chip_.fail("NVIC bit for an interrupt the LPC1768 does not have", kBase + offset);
          return;
        }
        fn(e);
      }
    }
  };
  if (offset >= 0x010 && offset < 0x020) {
    tick_.write(offset - 0x010, value);
  } else if (offset >= 0x100 && offset < 0x108) {
    for_bits(0x100, [&](int e) { irq_enabled_ |= 1ull << (e - exception::kFirstIrq); });
  } else if (offset >= 0x180 && offset < 0x188) {
    for_bits(0x180, [&](int e) { irq_enabled_ &= ~(1ull << (e - exception::kFirstIrq)); });
  } else if (offset >= 0x200 && offset < 0x208) {
    for_bits(0x200, [&](int e) { pending_[static_cast<std::size_t>(e)] = true; });
  } else if (offset >= 0x280 && offset < 0x288) {
    for_bits(0x280, [&](int e) { pending_[static_cast<std::size_t>(e)] = false; });
  } else if (offset >= 0x400 && offset < 0x424) {
    for (std::uint32_t b = 0; b < 4; ++b) write_byte(offset + b, static_cast<std::uint8_t>(value >> (8 * b)));
  } else if (offset >= 0xD18 && offset < 0xD24) {
    for (std::uint32_t b = 0; b < 4; ++b) write_byte(offset + b, static_cast<std::uint8_t>(value >> (8 * b)));
  } else {
    switch (offset) {
      case 0x008: break;  // ACTLR: write buffer / folding controls, no effect on the model
      case 0xF00:         // STIR
        if (value < exception::kIrqCount) set_pending(exception::kFirstIrq + static_cast<int>(value));
        break;
      case 0xD04:  // ICSR: NMIPENDSET, PENDSVSET/CLR, PENDSTSET/CLR
        if ((value & (1u << 31)) != 0) set_pending(exception::kNmi);
        if ((value & (1u << 28)) != 0) set_pending(exception::kPendSv);
        if ((value & (1u << 27)) != 0) pending_[exception::kPendSv] = false;
        if ((value & (1u << 26)) != 0) set_pending(exception::kSysTick);
        if ((value & (1u << 25)) != 0) pending_[exception::kSysTick] = false;
        break;
      case 0xD08:
        if ((value & 0x7Fu) != 0) {
          chip_.fail("VTOR not aligned to 128 bytes (UM10360 34.4.3.5)", kBase + offset);
        }
        vtor_ = value & 0x3FFFFF80u;
        break;
      case 0xD0C:
        if ((value >> 16) != 0x05FAu) {
          chip_.fail("AIRCR written without VECTKEY 0x05FA (ARMv7-M B3.2.6)", kBase + offset);
          return;
        }
        aircr_prigroup_ = (value >> 8) & 7u;
        if ((value & 4u) != 0) chip_.request_reset(ResetKind::system_request);
        if ((value & 1u) != 0) chip_.fail("AIRCR.VECTRESET is for debuggers only", kBase + offset);
        break;
      case 0xD10:
        scr_ = value & 0x16u;
        if ((scr_ & 0x12u) != 0) chip_.fail("SLEEPONEXIT / SEVONPEND are not modelled", kBase + offset);
        break;
      case 0xD14: ccr_ = (value & 0x31Bu) | 0x200u; break;
      case 0xD24: shcsr_enables_ = value & (7u << 16); break;
      case 0xD28: cfsr_ &= ~value; break;  // write 1 to clear
      case 0xD2C: hfsr_ &= ~value; break;
      case 0xD34: mmfar_ = value; break;
      case 0xD38: bfar_ = value; break;
      default:
        chip_.fail("write to a system control space register the model does not know", kBase + offset);
        return;
    }
  }
  chip_.peripheral_changed();
}

}  // namespace wimu::lpc1768emu
