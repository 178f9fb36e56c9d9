#include "bsp/lpc1768/emulator/i2c2.hpp"

#include "bsp/lpc1768/emulator/gpio_ports.hpp"
#include "bsp/lpc1768/emulator/pin_connect.hpp"

#include <string>

namespace wimu::lpc1768emu {
namespace {
constexpr std::uint8_t kPclkReg = 1;
constexpr std::uint8_t kPclkShift = 20;
constexpr std::uint32_t kMaxBusHz = 400'000;
}  // namespace

I2c2::I2c2(ChipContext& chip, const PinConnect& pins, GpioPorts& gpio,
           hostsim::VirtualClock& device_clock)
    : chip_(chip), pins_(pins), gpio_(gpio), device_clock_(device_clock) {
  reset();
  gpio_.set_sda_hold([this]() { return bus_stuck(); });
}

void I2c2::attach(std::uint8_t address7, hostsim::SimI2cDevice& device) {
  devices_[address7 & 0x7Fu] = &device;
}

void I2c2::set_faults(const hostsim::FaultPlan* plan, std::uint64_t seed) {
  faults_ = plan;
  fault_rng_ = hostsim::DeterministicRng(seed);
}

void I2c2::reset() {
  con_ = 0;
  si_ = false;
  stat_ = 0xF8;
  dat_ = 0;
  for (auto& a : adr_) a = 0;
  for (auto& m : mask_) m = 0;
  sclh_ = scll_ = 4;
  mmctrl_ = 0;
  phase_ = Phase::idle;
  action_ = Action::none;
  action_done_ps_ = kNever;
  target_ = nullptr;
  reading_ = false;
  write_phase_.clear();
  // The slave is not reset with the MCU: a write phase cut short simply never arrives.
}

void I2c2::sync_device_clock() {
  device_clock_.advance_to(chip_.now_ps() / kPsPerMicrosecond);
}

bool I2c2::bus_stuck() const {
  return faults_ != nullptr && faults_->stuck_at(ps_to_seconds(chip_.now_ps()));
}

Picoseconds I2c2::scl_period_ps() const {
  return cycles_to_ps(static_cast<std::uint64_t>(sclh_) + scll_, chip_.pclk_hz(kPclkReg, kPclkShift));
}

void I2c2::schedule(Action action, std::uint32_t scl_periods) {
  action_ = action;
  action_done_ps_ = chip_.now_ps() + scl_periods * scl_period_ps();
  chip_.peripheral_changed();
}

void I2c2::commit_writes() {
  if (target_ != nullptr && !write_phase_.empty()) {
    sync_device_clock();
    (void)target_->on_transfer(write_phase_.data(), static_cast<std::uint8_t>(write_phase_.size()),
                               nullptr, 0);
  }
  write_phase_.clear();
}

// SI is clear (or STA was just set on an idle bus): the controller acts on STA/STO/AA/I2DAT.
void I2c2::proceed(std::uint32_t address) {
  if (!enabled() || si_ || action_ != Action::none) return;
  const bool sta = (con_ & kSta) != 0;
  const bool sto = (con_ & kSto) != 0;
  if (phase_ == Phase::idle) {
    if (!sta) return;
    if (pins_.function(0, GpioPorts::kSdaPin) != 2u || pins_.function(0, GpioPorts::kSclPin) != 2u) {
      chip_.fail("I2C2 START while SDA2/SCL2 are not routed to P0.10/P0.11 (PINSEL0)", address);
      return;
    }
    if (!pins_.open_drain(0, GpioPorts::kSdaPin) || !pins_.open_drain(0, GpioPorts::kSclPin)) {
      chip_.fail("I2C2 pads P0.10/P0.11 not open drain (PINMODE_OD0): the MCU would drive the bus high",
                 address);
      return;
    }
    if (sclh_ < 4 || scll_ < 4) {
      chip_.fail("I2SCLH/I2SCLL below 4 (UM10360 19.8.5)", address);
      return;
    }
    const std::uint64_t bus_hz = chip_.pclk_hz(kPclkReg, kPclkShift) / (sclh_ + scll_);
    if (bus_hz > kMaxBusHz + kMaxBusHz / 100u) {
      chip_.fail("I2C2 SCL at " + std::to_string(bus_hz) + " Hz, above 400 kHz (UM10360 19.1)", address);
      return;
    }
    if (bus_stuck()) return;  // SDA low: the bus never looks free, START waits forever
    nacked_this_transfer_ = false;
    if (faults_ != nullptr && !faults_->nacks.empty()) {
      // One draw per transfer whenever NACKs are planned (hostsim/sim_i2c_bus.cpp does the same).
      nacked_this_transfer_ = fault_rng_.bernoulli(faults_->nack_probability(ps_to_seconds(chip_.now_ps())));
    }
    schedule(Action::start, 1);
    return;
  }
  if (sto) {
    schedule(Action::stop, 1);
    return;
  }
  if (sta) {  // repeated START
    commit_writes();
    schedule(Action::start, 1);
    return;
  }
  switch (stat_) {
    case 0x08:
    case 0x10: schedule(Action::address, 9); break;
    case 0x18:
    case 0x28: schedule(Action::write_byte, 9); break;
    case 0x40:
    case 0x50: schedule(Action::read_byte, 9); break;
    default:
      chip_.fail("I2C2: SI cleared in state 0x" + std::to_string(stat_) +
                     " without STA or STO (tables 399/400 allow no other action)",
                 address);
      break;
  }
}

void I2c2::complete(Action action) {
  action_ = Action::none;
  action_done_ps_ = kNever;
  sync_device_clock();
  switch (action) {
    case Action::start:
      ++counters_.starts;
      stat_ = phase_ == Phase::idle ? 0x08u : 0x10u;
      phase_ = Phase::started;
      // STA stays set until software clears it: left set, it repeats the START (table 399).
      break;
    case Action::address: {
      const auto address7 = static_cast<std::uint8_t>((dat_ >> 1) & 0x7Fu);
      reading_ = (dat_ & 1u) != 0;
      hostsim::SimI2cDevice* device = devices_[address7];
      bool ack = device != nullptr && !nacked_this_transfer_ && device->acknowledges_address();
      if (nacked_this_transfer_) ++counters_.injected_nacks;
      if (!ack) ++counters_.address_nacks;
      target_ = ack ? device : nullptr;
      stat_ = reading_ ? (ack ? 0x40u : 0x48u) : (ack ? 0x18u : 0x20u);
      phase_ = reading_ ? Phase::receiving : Phase::transmitting;
      break;
    }
    case Action::write_byte:
      ++counters_.bytes_written;
      write_phase_.push_back(static_cast<std::uint8_t>(dat_));
      stat_ = 0x28;
      break;
    case Action::read_byte: {
      std::uint8_t byte = 0xFF;
      if (target_ != nullptr) (void)target_->on_transfer(nullptr, 0, &byte, 1);
      ++counters_.bytes_read;
      dat_ = byte;
      stat_ = (con_ & kAa) != 0 ? 0x50u : 0x58u;
      break;
    }
    case Action::stop:
      ++counters_.stops;
      commit_writes();
      con_ &= ~kSto;  // cleared by the hardware when the STOP is on the bus
      phase_ = Phase::idle;
      target_ = nullptr;
      stat_ = 0xF8;
      // STA and STO together: STOP, then START (table 399).
      if ((con_ & kSta) != 0) proceed(kBase);
      chip_.peripheral_changed();
      return;
    case Action::none: return;
  }
  si_ = true;
  chip_.peripheral_changed();
}

void I2c2::advance_to(Picoseconds now_ps) {
  if (action_ != Action::none && now_ps >= action_done_ps_) complete(action_);
}

std::uint32_t I2c2::read(std::uint32_t offset) {
  advance_to(chip_.now_ps());
  switch (offset) {
    case 0x00: return con_ | (si_ ? kSi : 0u);
    case 0x04: return stat_;
    case 0x08: return dat_;
    case 0x0C: return adr_[0];
    case 0x10: return sclh_;
    case 0x14: return scll_;
    case 0x1C: return mmctrl_;
    case 0x20: case 0x24: case 0x28: return adr_[1 + (offset - 0x20) / 4];
    case 0x30: case 0x34: case 0x38: case 0x3C: return mask_[(offset - 0x30) / 4];
    default:
      chip_.fail("I2C2: read of a register the block does not have (I2CONCLR is write-only)",
                 kBase + offset);
      return 0;
  }
}

void I2c2::write(std::uint32_t offset, std::uint32_t value) {
  advance_to(chip_.now_ps());
  switch (offset) {
    case 0x00:  // I2CONSET
      if ((value & kSi) != 0) {
        chip_.fail("I2C2: SI set by software", kBase + offset);
        return;
      }
      con_ |= value & (kAa | kSto | kSta | kEn);
      if (si_ == false) proceed(kBase + offset);
      break;
    case 0x08:
      if (!si_) {
        chip_.fail("I2C2: I2DAT written while SI is 0 (UM10360 19.8.3)", kBase + offset);
        return;
      }
      dat_ = value & 0xFFu;
      break;
    case 0x0C: adr_[0] = value & 0xFFu; break;
    case 0x10: sclh_ = value & 0xFFFFu; break;
    case 0x14: scll_ = value & 0xFFFFu; break;
    case 0x18: {  // I2CONCLR
      const bool was_enabled = enabled();
      con_ &= ~(value & (kAa | kSta | kEn));
      if ((value & kSi) != 0) si_ = false;
      if (was_enabled && !enabled()) {
        // Off the bus at once, mid-transfer or not (19.8.1: I2EN = 0 resets the state).
        phase_ = Phase::idle;
        action_ = Action::none;
        action_done_ps_ = kNever;
        target_ = nullptr;
        write_phase_.clear();
        si_ = false;
        stat_ = 0xF8;
        con_ &= ~kSto;
      }
      proceed(kBase + offset);
      break;
    }
    case 0x1C: mmctrl_ = value; break;
    case 0x20: case 0x24: case 0x28: adr_[1 + (offset - 0x20) / 4] = value & 0xFFu; break;
    case 0x30: case 0x34: case 0x38: case 0x3C: mask_[(offset - 0x30) / 4] = value & 0xFEu; break;
    default:
      chip_.fail("I2C2: write to a register the block does not have", kBase + offset);
      return;
  }
  chip_.peripheral_changed();
}

}  // namespace wimu::lpc1768emu
