#include "bsp/lpc1768/emulator/system_control.hpp"

#include <string>

namespace wimu::lpc1768emu {
namespace {

constexpr std::uint32_t kPll0StatEnabled = 1u << 24;
constexpr std::uint32_t kPll0StatConnected = 1u << 25;
constexpr std::uint32_t kPll0StatLocked = 1u << 26;
constexpr std::uint32_t kScsOscEnable = 1u << 5;
constexpr std::uint32_t kScsOscReady = 1u << 6;
constexpr std::uint64_t kFccoMinHz = 275'000'000;
constexpr std::uint64_t kFccoMaxHz = 550'000'000;
constexpr std::uint32_t kCclkMaxHz = 100'000'000;
constexpr std::uint32_t kRtcOscillatorHz = 32'768;

}  // namespace

SystemControl::SystemControl(ChipContext& chip, const SystemControlConfig& config)
    : chip_(chip), config_(config) {
  reset();
}

void SystemControl::reset() {
  // Reset values, UM10360 tables 7, 20, 46 and 587; RSID keeps its bits across resets (3.4.1).
  flashcfg_ = 0x303Au;
  pll_con_hold_ = pll_cfg_hold_ = pll_cfg_ = 0;
  pll_enabled_ = pll_connected_ = false;
  pll_lock_at_ps_ = kNever;
  feed_armed_ = false;
  for (auto& r : pll1_) r = 0;
  pcon_ = 0;
  pconp_ = 0x042887DEu;
  cclkcfg_ = 0;
  usbclkcfg_ = 0;
  clksrcsel_ = 0;
  for (auto& r : ext_) r = 0;
  scs_ = 0;
  oscillator_ready_at_ps_ = kNever;
  pclksel_[0] = pclksel_[1] = 0;
  clkoutcfg_ = 0;
  cclk_hz_ = kIrcHz;
}

void SystemControl::note_reset(ResetKind kind) {
  switch (kind) {
    case ResetKind::power_on: rsid_ = 1u << 0; break;
    case ResetKind::pin: rsid_ |= 1u << 1; break;
    case ResetKind::watchdog: rsid_ |= 1u << 2; break;
    case ResetKind::system_request: break;  // SYSRESETREQ sets no RSID bit
  }
}

void SystemControl::fail(const char* what, std::uint32_t offset) {
  chip_.fail(std::string("SYSCON: ") + what, kBase + offset);
}

std::uint32_t SystemControl::pll_input_hz() const {
  switch (clksrcsel_ & 3u) {
    case 1: return config_.crystal_hz;
    case 2: return kRtcOscillatorHz;
    default: return kIrcHz;
  }
}

std::uint64_t SystemControl::fcco_hz() const {
  return 2ull * pll0_multiplier() * pll_input_hz() / pll0_pre_divider();
}

std::uint32_t SystemControl::pll0stat() const {
  std::uint32_t v = pll_cfg_ & 0x00FF7FFFu;
  if (pll_enabled_) v |= kPll0StatEnabled;
  if (pll_connected_) v |= kPll0StatConnected;
  if (pll_enabled_ && chip_.now_ps() >= pll_lock_at_ps_) v |= kPll0StatLocked;
  return v;
}

std::uint32_t SystemControl::pclk_hz(std::uint8_t reg, std::uint8_t shift) const {
  const std::uint32_t field = (pclksel_[reg & 1u] >> shift) & 3u;
  const bool can_block = reg == 0 && shift >= 26;  // CAN1, CAN2, acceptance filter: 11 = /6
  switch (field) {
    case 1: return cclk_hz_;
    case 2: return cclk_hz_ / 2u;
    case 3: return cclk_hz_ / (can_block ? 6u : 8u);
    default: return cclk_hz_ / 4u;
  }
}

void SystemControl::update_cclk(std::uint32_t offset) {
  const std::uint64_t source = pll_connected_ ? fcco_hz() : pll_input_hz();
  const auto cclk = static_cast<std::uint32_t>(source / (cclkcfg_ + 1u));
  if (cclk > kCclkMaxHz) {
    fail(("CCLK " + std::to_string(cclk) + " Hz above 100 MHz (UM10360 4.7.1)").c_str(), offset);
    return;
  }
  // FLASHTIM + 1 CPU clocks per flash access; table 588 asks for one per started 20 MHz.
  const std::uint32_t needed = (cclk + 19'999'999u) / 20'000'000u;
  const std::uint32_t configured = ((flashcfg_ >> 12) & 0xFu) + 1u;
  if (configured < needed) {
    fail(("FLASHCFG gives " + std::to_string(configured) + " flash clocks, CCLK " +
          std::to_string(cclk) + " Hz needs " + std::to_string(needed) + " (UM10360 table 588)")
             .c_str(),
         offset);
    return;
  }
  if (cclk != cclk_hz_) {
    chip_.clocks_changing();
    cclk_hz_ = cclk;
    chip_.peripheral_changed();
  }
}

void SystemControl::apply_feed() {
  const bool enable = (pll_con_hold_ & 1u) != 0;
  const bool connect = (pll_con_hold_ & 2u) != 0;
  if (pll_cfg_hold_ != pll_cfg_ && (pll_enabled_ || enable)) {
    fail("PLL0CFG changed while PLL0 is enabled (UM10360 4.5.13 step 6)", 0x08C);
    return;
  }
  pll_cfg_ = pll_cfg_hold_;
  if (connect && !enable) {
    fail("PLL0 connected while disabled (UM10360 4.5.13)", 0x08C);
    return;
  }
  if (pll_connected_ && !connect && !enable) {
    fail("PLL0 disconnected and disabled in one feed (UM10360 4.5.13 steps 1-2)", 0x08C);
    return;
  }
  if (enable && !pll_enabled_) {
    const std::uint64_t f = fcco_hz();
    if (f < kFccoMinHz || f > kFccoMaxHz) {
      fail(("PLL0 enabled with FCCO " + std::to_string(f) + " Hz outside 275..550 MHz "
            "(UM10360 4.5.10)").c_str(), 0x08C);
      return;
    }
    if (clksrcsel_ == 1 && chip_.now_ps() < oscillator_ready_at_ps_) {
      fail("PLL0 enabled on the main oscillator before OSCSTAT (UM10360 3.7.1)", 0x08C);
      return;
    }
    pll_lock_at_ps_ = chip_.now_ps() + config_.pll_lock_ps;
    chip_.peripheral_changed();
  }
  if (!enable) pll_lock_at_ps_ = kNever;
  if (connect && !pll_connected_) {
    if (chip_.now_ps() < pll_lock_at_ps_) {
      fail("PLL0 connected before PLOCK0 (UM10360 4.5.13 step 8)", 0x08C);
      return;
    }
    if (cclkcfg_ < 2u) {
      fail("PLL0 connected with CCLKCFG 0 or 1 (UM10360 4.7.1)", 0x08C);
      return;
    }
  }
  pll_enabled_ = enable;
  pll_connected_ = connect;
  update_cclk(0x08C);
}

Picoseconds SystemControl::next_event_ps() const { return kNever; }
void SystemControl::advance_to(Picoseconds /*now_ps*/) {}

std::uint32_t SystemControl::read(std::uint32_t offset) {
  if (feed_armed_) {
    fail("PLL0 feed sequence interrupted by a read (UM10360 4.5.8)", offset);
    feed_armed_ = false;
  }
  switch (offset) {
    case 0x000: return flashcfg_;
    case 0x080: return pll_con_hold_;
    case 0x084: return pll_cfg_hold_;
    case 0x088: return pll0stat();
    case 0x0A0: case 0x0A4: case 0x0A8: return pll1_[(offset - 0x0A0) / 4];
    case 0x0C0: return pcon_;
    case 0x0C4: return pconp_;
    case 0x104: return cclkcfg_;
    case 0x108: return usbclkcfg_;
    case 0x10C: return clksrcsel_;
    case 0x140: case 0x148: case 0x14C: return ext_[(offset - 0x140) / 4];
    case 0x180: return rsid_;
    case 0x1A0: {
      std::uint32_t v = scs_;
      if ((scs_ & kScsOscEnable) != 0 && chip_.now_ps() >= oscillator_ready_at_ps_) v |= kScsOscReady;
      return v;
    }
    case 0x1A8: return pclksel_[0];
    case 0x1AC: return pclksel_[1];
    case 0x1C8: return clkoutcfg_;
    default:
      fail("read of a register SYSCON does not have (or the model does not know)", offset);
      return 0;
  }
}

void SystemControl::write(std::uint32_t offset, std::uint32_t value) {
  if (offset == 0x08C) {
    if (value == 0xAAu && !feed_armed_) {
      feed_armed_ = true;
    } else if (value == 0x55u && feed_armed_) {
      feed_armed_ = false;
      apply_feed();
    } else {
      feed_armed_ = false;
      fail("PLL0FEED written out of order (0xAA then 0x55, UM10360 4.5.8)", offset);
    }
    return;
  }
  if (feed_armed_) {
    feed_armed_ = false;
    fail("PLL0 feed sequence interrupted by another SYSCON write (UM10360 4.5.8)", offset);
    return;
  }
  switch (offset) {
    case 0x000: flashcfg_ = value; update_cclk(offset); break;
    case 0x080: pll_con_hold_ = value & 3u; break;
    case 0x084: pll_cfg_hold_ = value & 0x00FF7FFFu; break;
    case 0x0A0: case 0x0A4: pll1_[(offset - 0x0A0) / 4] = value; break;
    case 0x0AC:
      if ((pll1_[0] & 2u) != 0) fail("PLL1 (USB) connect is not modelled", offset);
      break;
    case 0x0C0:
      if ((value & 3u) != 0) fail("power-down / deep-sleep modes (PCON) are not modelled", offset);
      pcon_ = value;
      break;
    case 0x0C4: pconp_ = value; chip_.peripheral_changed(); break;
    case 0x104: cclkcfg_ = value & 0xFFu; update_cclk(offset); break;
    case 0x108: usbclkcfg_ = value; break;
    case 0x10C:
      if (pll_connected_) {
        fail("CLKSRCSEL changed while PLL0 is connected (UM10360 4.4.1)", offset);
        return;
      }
      if ((value & 3u) == 1u && chip_.now_ps() < oscillator_ready_at_ps_) {
        fail("main oscillator selected before OSCSTAT (UM10360 3.7.1)", offset);
        return;
      }
      clksrcsel_ = value & 3u;
      update_cclk(offset);
      break;
    case 0x140: case 0x148: case 0x14C: ext_[(offset - 0x140) / 4] = value; break;
    case 0x180: rsid_ &= ~(value & 0xFu); break;
    case 0x1A0:
      if ((value & kScsOscEnable) != 0 && (scs_ & kScsOscEnable) == 0) {
        oscillator_ready_at_ps_ = chip_.now_ps() + config_.oscillator_start_ps;
      }
      if ((value & kScsOscEnable) == 0) oscillator_ready_at_ps_ = kNever;
      scs_ = value & 0x30u;
      break;
    case 0x1A8:
    case 0x1AC:
      if (pll_connected_) {
        fail("PCLKSEL written while PLL0 is connected (LPC176x errata, PCLKSELx.1)", offset);
        return;
      }
      chip_.clocks_changing();
      pclksel_[(offset - 0x1A8) / 4] = value;
      chip_.peripheral_changed();
      break;
    case 0x1C8: clkoutcfg_ = value; break;
    default:
      fail("write to a register SYSCON does not have (or the model does not know)", offset);
      break;
  }
}

}  // namespace wimu::lpc1768emu
