#include "tests/drivers/bmp085/fake_bmp085_bus.hpp"

namespace wimu::drivers::test {

namespace {
// Datasheet maximum conversion times: the fake's results become available exactly then.
std::uint32_t conversion_us(std::uint8_t cmd) {
  if (cmd == 0x2E) return 4500;
  switch (cmd >> 6) {
    case 0: return 4500;
    case 1: return 7500;
    case 2: return 13500;
    default: return 25500;
  }
}
bool reached(std::uint32_t now, std::uint32_t t) {
  return static_cast<std::uint32_t>(now - t) < 0x80000000u;
}
}  // namespace

FakeBmp085Bus::FakeBmp085Bus(VirtualClock& clock) : clock_(clock) {
  set_calibration(kDatasheetCalibration);
}

void FakeBmp085Bus::set_calibration(const Bmp085Calibration& cal) {
  std::uint16_t words[kCalibrationWords];
  calibration_to_words(cal, words);
  for (std::size_t i = 0; i < kCalibrationWords; ++i) set_calibration_word(i, words[i]);
}

void FakeBmp085Bus::set_calibration_word(std::size_t index, std::uint16_t word) {
  regs_[0xAA + 2 * index] = static_cast<std::uint8_t>(word >> 8);
  regs_[0xAA + 2 * index + 1] = static_cast<std::uint8_t>(word & 0xFF);
}

bool FakeBmp085Bus::converting(std::uint32_t now_us) const {
  return conversion_running_ && !reached(now_us, conversion_end_us_);
}

int FakeBmp085Bus::transfers_during_conversion() const {
  int n = 0;
  for (const auto& t : log) n += t.during_conversion ? 1 : 0;
  return n;
}

bsp::I2cStatus FakeBmp085Bus::injected(const bsp::I2cTransfer& transfer, bool& hang) {
  hang = false;
  fault_seen_.resize(faults.size(), 0);
  if (transfer.write_length == 0) return bsp::I2cStatus::ok;
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const Fault& f = faults[i];
    if (f.reg != transfer.write_data[0]) continue;
    if (f.read_length != 0xFF && f.read_length != transfer.read_length) continue;
    const int seen = fault_seen_[i]++;
    if (seen < f.skip) continue;
    if (f.count >= 0 && seen >= f.skip + f.count) continue;
    hang = f.hang;
    return f.status;
  }
  return bsp::I2cStatus::ok;
}

bsp::I2cStatus FakeBmp085Bus::start(const bsp::I2cTransfer& transfer) {
  const std::uint32_t now = clock_.now_us;
  if (!applied_ || hanging_) return bsp::I2cStatus::busy;  // the fake would be misused
  LoggedTransfer entry;
  entry.start_us = now;
  entry.address7 = transfer.address7;
  for (std::uint8_t i = 0; i < transfer.write_length; ++i) {
    entry.write.push_back(transfer.write_data[i]);
  }
  entry.read_length = transfer.read_length;
  entry.during_conversion = converting(now);

  bool hang = false;
  bsp::I2cStatus result = transfer.address7 == address7 ? injected(transfer, hang)
                                                         : bsp::I2cStatus::address_nack;
  entry.result = result;
  log.push_back(entry);

  current_ = transfer;
  final_status_ = result;
  // Until the transfer has ended, the read buffer holds junk: a driver that used it early
  // would deliver 0xEE.. values, which no test expects.
  for (std::uint8_t i = 0; i < transfer.read_length; ++i) transfer.read_data[i] = 0xEE;
  if (pending_us == 0 && !hang) {
    applied_ = false;
    complete(now);
    return status_;
  }
  hanging_ = hang;
  applied_ = false;
  complete_at_us_ = now + pending_us;
  status_ = bsp::I2cStatus::pending;
  return bsp::I2cStatus::pending;
}

void FakeBmp085Bus::complete(std::uint32_t at_us) const {
  applied_ = true;
  status_ = final_status_;
  if (final_status_ != bsp::I2cStatus::ok) return;
  const bsp::I2cTransfer& t = current_;
  auto* regs = const_cast<std::uint8_t*>(regs_);  // the chip changes as time passes
  if (t.write_length >= 2) {
    const std::uint8_t reg = t.write_data[0];
    const std::uint8_t value = t.write_data[1];
    if (reg == 0xF4) {
      // The conversion starts at the STOP: its result appears after the datasheet maximum.
      conversion_running_ = true;
      conversion_cmd_ = value;
      conversion_end_us_ = at_us + conversion_us(value) + late_us;
      const_cast<FakeBmp085Bus*>(this)->conversions_started++;
      regs[0xF4] = static_cast<std::uint8_t>(value & ~0x20u);  // reads back, SCO added below
      if (!result_holds_previous) {
        // The result registers read as junk until the conversion ends.
        regs[0xF6] = 0xEE;
        regs[0xF7] = 0xEE;
        regs[0xF8] = 0xEE;
      }
    }
    return;
  }
  if (t.write_length == 1 && t.read_length > 0) {
    std::uint8_t reg = t.write_data[0];
    if (reg == 0xF6) {
      if (conversion_running_ && !reached(at_us, conversion_end_us_)) {
        const_cast<FakeBmp085Bus*>(this)->early_reads++;
      } else if (conversion_running_) {
        conversion_running_ = false;
        if (conversion_cmd_ == 0x2E) {
          regs[0xF6] = static_cast<std::uint8_t>(ut >> 8);
          regs[0xF7] = static_cast<std::uint8_t>(ut & 0xFF);
          regs[0xF8] = 0;
        } else {
          const unsigned oss = conversion_cmd_ >> 6;
          const std::uint32_t word =
              (up << (8 - oss)) | (xlsb_low_bits & ((1u << (8 - oss)) - 1u));
          regs[0xF6] = static_cast<std::uint8_t>(word >> 16);
          regs[0xF7] = static_cast<std::uint8_t>((word >> 8) & 0xFF);
          regs[0xF8] = static_cast<std::uint8_t>(word & 0xFF);
        }
      }
    }
    regs[0xD0] = chip_id;
    if (reg == 0xF4) {
      const_cast<FakeBmp085Bus*>(this)->sco_reads++;
      const bool busy = conversion_running_ && !reached(at_us, conversion_end_us_);
      if (implements_sco) {
        regs[0xF4] = static_cast<std::uint8_t>(busy ? (regs[0xF4] | 0x20u) : (regs[0xF4] & ~0x20u));
      } else {
        regs[0xF4] = conversion_cmd_;  // the command as written, bit 5 included, forever
      }
    }
    for (std::uint8_t i = 0; i < t.read_length; ++i) {
      t.read_data[i] = regs[static_cast<std::uint8_t>(reg + i)];
    }
  }
}

bsp::I2cStatus FakeBmp085Bus::status() const {
  if (!applied_ && !hanging_ && reached(clock_.now_us, complete_at_us_)) {
    complete(complete_at_us_);
  }
  return status_;
}

void FakeBmp085Bus::abort() {
  ++aborts;
  if (!applied_) {
    applied_ = true;
    hanging_ = false;
    status_ = bsp::I2cStatus::timeout;
  }
}

}  // namespace wimu::drivers::test
