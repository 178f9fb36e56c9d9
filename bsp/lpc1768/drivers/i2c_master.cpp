#include "bsp/lpc1768/drivers/i2c_master.hpp"

#include "bsp/lpc1768/drivers/i2c_timing.hpp"
#include "bsp/lpc1768/drivers/interrupt_lock.hpp"

namespace wimu::bsp::lpc1768 {

I2cMaster::I2cMaster(I2cRegisters& regs, const bsp::Clock& clock, I2cBusLines& lines)
    : regs_(regs), clock_(clock), lines_(lines) {}

bool I2cMaster::init(const I2cMasterConfig& config) {
  config_ = config;
  const I2cSclTiming timing = compute_i2c_scl(config.pclk_hz, config.bus_hz);
  if (!timing.ok) return false;
  regs_.conclr = i2c::kEn | i2c::kSta | i2c::kSi | i2c::kAa;
  regs_.sclh = timing.high_cycles;
  regs_.scll = timing.low_cycles;
  status_ = I2cStatus::ok;
  // A slave left mid-transfer by a reset of the MCU alone holds SDA: free it before use.
  const bool ok = recover_bus();
  regs_.conset = i2c::kEn;
  return ok;
}

bool I2cMaster::recover_bus() {
  ++counters_.recoveries;
  const I2cRecoveryReport report = recover_i2c_bus(lines_);
  const bool ok = report.result == I2cRecoveryResult::bus_free;
  if (!ok) ++counters_.recovery_failures;
  recovery_needed_ = !ok;
  return ok;
}

I2cStatus I2cMaster::start(const I2cTransfer& transfer) {
  if (status() == I2cStatus::pending) return I2cStatus::busy;
  if ((transfer.write_length > 0 && transfer.write_data == nullptr) ||
      (transfer.read_length > 0 && transfer.read_data == nullptr) || transfer.address7 > 0x7F) {
    ++counters_.invalid_requests;
    status_ = I2cStatus::bus_error;
    return I2cStatus::bus_error;
  }
  if (recovery_needed_) {
    regs_.conclr = i2c::kEn | i2c::kSta | i2c::kSi | i2c::kAa;
    const bool freed = recover_bus();
    if (!freed) {
      regs_.conset = i2c::kEn;
      ++counters_.bus_errors;
      status_ = I2cStatus::bus_error;
      return I2cStatus::bus_error;
    }
  }
  transfer_ = transfer;
  write_index_ = 0;
  read_index_ = 0;
  const std::uint32_t bytes = 2u + transfer.write_length + transfer.read_length;
  deadline_us_ = clock_.now_us() + config_.timeout_base_us + config_.timeout_per_byte_us * bytes;
  ++counters_.transfers;
  status_ = I2cStatus::pending;  // before STA: the interrupt may come at once
  regs_.conclr = i2c::kSi | i2c::kAa;
  regs_.conset = i2c::kEn | i2c::kSta;  // (re-)enabled after a recovery, and START
  return I2cStatus::pending;
}

void I2cMaster::stop_controller() const {
  // Disabling the controller drops it off the bus at once; recovery then sends the STOP a
  // held bus needs, and the controller is enabled again.
  regs_.conclr = i2c::kEn | i2c::kSta | i2c::kSi | i2c::kAa;
  recovery_needed_ = true;
}

I2cStatus I2cMaster::status() const {
  if (status_ == I2cStatus::pending && time_reached(clock_.now_us(), deadline_us_)) {
    const InterruptLock lock;
    if (status_ == I2cStatus::pending) {  // the interrupt may have finished it meanwhile
      stop_controller();
      ++counters_.timeouts;
      status_ = I2cStatus::timeout;
    }
  }
  return status_;
}

void I2cMaster::abort() {
  const InterruptLock lock;
  if (status_ != I2cStatus::pending) return;
  stop_controller();
  ++counters_.aborts;
  status_ = I2cStatus::timeout;
}

void I2cMaster::finish(I2cStatus result) {
  switch (result) {
    case I2cStatus::address_nack: ++counters_.address_nacks; break;
    case I2cStatus::data_nack: ++counters_.data_nacks; break;
    case I2cStatus::arbitration_lost: ++counters_.arbitration_lost; break;
    case I2cStatus::bus_error: ++counters_.bus_errors; break;
    default: break;
  }
  status_ = result;
}

void I2cMaster::on_interrupt() {
  const std::uint32_t code = regs_.stat & 0xF8u;
  if (code == i2c::kNoInformation) return;  // SI not set: nothing to do
  if (status_ != I2cStatus::pending) {
    // Late interrupt of a transfer already ended (timeout / abort): release the bus.
    regs_.conset = i2c::kSto;
    regs_.conclr = i2c::kSi | i2c::kSta | i2c::kAa;
    return;
  }
  const std::uint8_t sla_w = static_cast<std::uint8_t>(transfer_.address7 << 1);
  const std::uint8_t sla_r = static_cast<std::uint8_t>(sla_w | 1u);
  // Sets STO with SI cleared in the same step: the controller then sends the STOP.
  auto stop_with = [this](I2cStatus result) {
    regs_.conset = i2c::kSto;
    regs_.conclr = i2c::kSi | i2c::kSta | i2c::kAa;
    finish(result);
  };
  // After the write phase (or an empty one): a repeated START for the read phase, or STOP.
  auto after_write_phase = [&]() {
    if (transfer_.read_length > 0) {
      regs_.conset = i2c::kSta;
      regs_.conclr = i2c::kSi;
    } else {
      stop_with(I2cStatus::ok);
    }
  };
  auto send_next_or_finish = [&]() {
    if (write_index_ < transfer_.write_length) {
      regs_.dat = transfer_.write_data[write_index_];
      write_index_ = static_cast<std::uint8_t>(write_index_ + 1);
      regs_.conclr = i2c::kSi | i2c::kSta;
    } else {
      after_write_phase();
    }
  };
  // ACK every byte but the last one of the read phase.
  auto arm_ack_for_next = [&]() {
    const int remaining = transfer_.read_length - read_index_;
    if (remaining > 1) {
      regs_.conset = i2c::kAa;
      regs_.conclr = i2c::kSi | i2c::kSta;
    } else {
      regs_.conclr = i2c::kSi | i2c::kSta | i2c::kAa;
    }
  };

  switch (code) {
    case i2c::kStartSent:
      regs_.dat = (transfer_.write_length > 0 || transfer_.read_length == 0) ? sla_w : sla_r;
      regs_.conclr = i2c::kSi | i2c::kSta;
      break;
    case i2c::kRepeatedStartSent:
      regs_.dat = sla_r;
      regs_.conclr = i2c::kSi | i2c::kSta;
      break;
    case i2c::kAddressWriteAck:
    case i2c::kDataWriteAck:
      send_next_or_finish();
      break;
    case i2c::kAddressWriteNack:
    case i2c::kAddressReadNack:
      stop_with(I2cStatus::address_nack);
      break;
    case i2c::kDataWriteNack:
      stop_with(I2cStatus::data_nack);
      break;
    case i2c::kArbitrationLost:
      // The bus belongs to the other master now: no STOP, no new START.
      regs_.conclr = i2c::kSi | i2c::kSta | i2c::kAa;
      finish(I2cStatus::arbitration_lost);
      break;
    case i2c::kAddressReadAck:
      if (transfer_.read_length == 0) {
        stop_with(I2cStatus::bus_error);  // cannot happen: SLA+R is only sent to read
      } else {
        arm_ack_for_next();
      }
      break;
    case i2c::kDataReadAck:
    case i2c::kDataReadNack: {
      if (read_index_ >= transfer_.read_length) {
        stop_with(I2cStatus::bus_error);  // more data than asked for: a confused controller
        break;
      }
      transfer_.read_data[read_index_] = static_cast<std::uint8_t>(regs_.dat);
      read_index_ = static_cast<std::uint8_t>(read_index_ + 1);
      if (code == i2c::kDataReadNack) {
        // The NACK was ours (last byte) if all bytes are in; otherwise a byte came too early.
        stop_with(read_index_ == transfer_.read_length ? I2cStatus::ok : I2cStatus::bus_error);
      } else if (read_index_ == transfer_.read_length) {
        stop_with(I2cStatus::bus_error);  // we asked for NACK on the last byte, got ACK
      } else {
        arm_ack_for_next();
      }
      break;
    }
    case i2c::kBusError:
      // STO with SI cleared resets the controller's state without sending anything.
      recovery_needed_ = true;
      stop_with(I2cStatus::bus_error);
      break;
    default:
      // Slave-mode and reserved codes: the controller was addressed or confused.
      recovery_needed_ = true;
      stop_with(I2cStatus::bus_error);
      break;
  }
}

}  // namespace wimu::bsp::lpc1768
