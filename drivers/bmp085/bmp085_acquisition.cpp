// The BMP085 acquisition state machine (see bmp085_acquisition.hpp for the sequence).
//
// Timing rules, all enforced in one place (step()):
// - A conversion's result is read no earlier than datasheet maximum + conversion_margin_us
//   after the write that started it completed (the completion is seen by poll(), so the real
//   start is never later than the time the deadline is counted from).
// - While a conversion runs (or the chip starts up after a soft reset) no transfer of any kind
//   is made to the chip: `quiet_` holds every transfer back until quiet_until_us_. That also
//   covers a sample abandoned by an overrun: the next one waits for the running conversion.
// - Retries follow at once (the chip is idle when a read or a start write fails). A start
//   write that failed ambiguously (timeout, bus error) may still have started a conversion;
//   its retry restarts it, and the result is read a full conversion time after the retry.
// - At the deadline SCO (0xF4 bit 5) is read before the result: on a healthy chip the
//   conversion has ended by then, so this is not traffic during a conversion. Only a chip that
//   is late gets re-checks while it converts, one per kLateRecheckUs, a bounded number.
#include "drivers/bmp085/bmp085_acquisition.hpp"

#include "bsp/clock.hpp"
#include "drivers/bmp085/bmp085_registers.hpp"

namespace wimu::drivers {

namespace {

constexpr std::int32_t kMinTemperatureDc = -400;  // the chip's operating range, -40.0 C
constexpr std::int32_t kMaxTemperatureDc = 850;   // +85.0 C
constexpr std::int32_t kMinPressurePa = 30000;    // 300 hPa
constexpr std::int32_t kMaxPressurePa = 110000;   // 1100 hPa

}  // namespace

const char* to_string(Bmp085ConfigStatus status) {
  switch (status) {
    case Bmp085ConfigStatus::ok: return "ok";
    case Bmp085ConfigStatus::oss_out_of_range: return "oss out of range (0..3)";
    case Bmp085ConfigStatus::conversions_exceed_period:
      return "temperature + pressure conversions (with margins) do not fit the sample period";
    case Bmp085ConfigStatus::temperature_period_zero:
      return "temperature_every_n must be at least 1";
  }
  return "unknown configuration status";
}

// A sample that reads temperature needs, back to back: 4.5 ms + margin (temperature) and
// conversion(oss) + margin (pressure). With the default 500 us margin at 50 Hz (20 ms):
//   oss 0: 10.0 ms, oss 1: 13.0 ms, oss 2: 19.0 ms (accepted, see below), oss 3: 31.0 ms
//   (rejected; even pressure alone, 26 ms, would not fit).
// The transfers come on top (they are sequential with the waits) and are not part of this
// rule, which does not know the bus speed. Bits per transfer (S, 9 per byte, Sr, P):
//   start write 0xF4=cmd 29; SCO read 39; UT read 48; UP read 57.
//   Temperature + pressure sample: 29 + 39 + 48 + 29 + 39 + 57 = 241 bits (163 before the two
//   SCO reads were added) = 0.60 ms at 400 kHz (was 0.41 ms), 2.41 ms at 100 kHz.
// So oss 2 at 50 Hz still fits at 400 kHz: 19.0 + 0.60 = 19.60 ms, 0.40 ms left for interrupt
// and poll latency (was 0.59 ms); at 100 kHz it did not fit before (19 + 1.63 ms) and does not
// now (19 + 2.41 ms): the temperature samples would overrun. A late chip (SCO = 1) needs more
// than this by design and is given up rather than allowed to overrun (see on_sco_read()).
Bmp085ConfigStatus check_config(const Bmp085Config& config) {
  if (config.oss > bmp085_reg::kMaxOss) {
    return Bmp085ConfigStatus::oss_out_of_range;
  }
  if (config.temperature_every_n == 0) {
    return Bmp085ConfigStatus::temperature_period_zero;
  }
  const std::uint64_t needed_us = std::uint64_t{bmp085_reg::kTemperatureConversionUs} +
                                  bmp085_reg::pressure_conversion_us(config.oss) +
                                  2 * std::uint64_t{config.conversion_margin_us};
  if (needed_us > config.sample_period_us) {
    return Bmp085ConfigStatus::conversions_exceed_period;
  }
  return Bmp085ConfigStatus::ok;
}

Bmp085::Bmp085(bsp::I2cBus& bus, std::uint8_t address7) : bus_(bus), address7_(address7) {}

Bmp085ConfigStatus Bmp085::configure(const Bmp085Config& config) {
  const Bmp085ConfigStatus status = check_config(config);
  if (status == Bmp085ConfigStatus::ok) {
    config_ = config;
  }
  return status;
}

bool Bmp085::busy() const {
  return state_ == Bmp085State::probing || state_ == Bmp085State::calibrating ||
         state_ == Bmp085State::sampling;
}

std::uint32_t Bmp085::quiet_window_limit_us() const {
  // The longest silence the driver ever asks for; a quiet_until_us_ further away than this is
  // a stale deadline seen across the 2^32 us wrap, not a real one.
  const std::uint32_t longest = bmp085_reg::kStartUpUs > bmp085_reg::pressure_conversion_us(3)
                                    ? bmp085_reg::kStartUpUs
                                    : bmp085_reg::pressure_conversion_us(3);
  return longest + config_.conversion_margin_us;
}

void Bmp085::begin(std::uint32_t now_us) {
  if (transfer_active_) {
    bus_.abort();
    transfer_active_ = false;
  }
  calibrated_ = false;
  sco_confirmed_ = false;  // possibly another chip (power-cycled, replaced): learn it again
  have_temperature_ = false;
  have_last_up_ = false;
  same_up_count_ = 0;
  stuck_reported_ = false;
  init_health_ = 0;
  attempts_failed_ = 0;
  state_ = Bmp085State::probing;
  phase_ = Phase::probe;
  next_event_us_ = now_us;
  poll(now_us);
}

void Bmp085::start_sample(std::uint32_t now_us, std::uint32_t tag) {
  if (state_ == Bmp085State::sampling) {
    // The previous sample did not finish in its period: abandon it, delivered as an overrun.
    if (transfer_active_) {
      bus_.abort();
      transfer_active_ = false;
    }
    ++counters_.overruns;
    sample_.health |= bmp085_health::kOverrun;
    deliver(sample_);
    if (temperature_due_) {
      samples_until_temperature_ = 0;  // the temperature was not used: read it next time
    }
    state_ = Bmp085State::ready;
  }
  if (state_ != Bmp085State::ready) {
    // Not probed or not calibrated (or still starting up): a sample that says so at once.
    Bmp085Sample not_ready;
    not_ready.tag = tag;
    not_ready.oss = config_.oss;
    not_ready.health = static_cast<std::uint16_t>(
        bmp085_health::kNotReady |
        (init_health_ & (bmp085_health::kWrongChipId | bmp085_health::kCalibrationInvalid)));
    deliver(not_ready);
    return;
  }

  sample_ = Bmp085Sample{};
  sample_.tag = tag;
  sample_oss_ = config_.oss;
  sample_start_us_ = now_us;
  sample_.oss = sample_oss_;
  temperature_due_ = !have_temperature_ || samples_until_temperature_ == 0;
  if (temperature_due_) {
    samples_until_temperature_ = static_cast<std::uint16_t>(config_.temperature_every_n - 1);
  } else {
    --samples_until_temperature_;
  }
  attempts_failed_ = 0;
  state_ = Bmp085State::sampling;
  phase_ = temperature_due_ ? Phase::temperature_start : Phase::pressure_start;
  next_event_us_ = now_us;
  poll(now_us);
}

void Bmp085::poll(std::uint32_t now_us) {
  // Each step either waits (returns false) or makes progress; progress is finite (phases move
  // forward, retries are bounded), so this ends.
  while (busy() && step(now_us)) {
  }
}

void Bmp085::end_of_conversion(std::uint32_t now_us) {
  if (phase_ == Phase::temperature_wait || phase_ == Phase::pressure_wait) {
    eoc_seen_ = true;  // the pin says done: no SCO read needed
    quiet_until_us_ = now_us;
    next_event_us_ = now_us;
  }
}

bool Bmp085::step(std::uint32_t now_us) {
  if (quiet_) {
    const std::int32_t remaining = bsp::time_diff_us(quiet_until_us_, now_us);
    if (remaining > 0 &&
        static_cast<std::uint32_t>(remaining) <= quiet_window_limit_us()) {
      next_event_us_ = quiet_until_us_;
      return false;
    }
    quiet_ = false;
  }
  switch (phase_) {
    case Phase::temperature_wait:
    case Phase::pressure_wait: {
      // The deadline has passed (quiet_ is over): read now, and say so if we are late.
      const std::int32_t late_us = bsp::time_diff_us(now_us, quiet_until_us_);
      if (late_us > 0 && static_cast<std::uint32_t>(late_us) > config_.conversion_margin_us) {
        mark_late();
      }
      const bool temperature = phase_ == Phase::temperature_wait;
      if (eoc_seen_) {
        phase_ = temperature ? Phase::temperature_read : Phase::pressure_read;
      } else {
        phase_ = temperature ? Phase::temperature_check : Phase::pressure_check;
      }
      attempts_failed_ = 0;
      return true;
    }
    case Phase::none: return false;
    default: return step_transfer(now_us);
  }
}

void Bmp085::prepare_transfer(bsp::I2cTransfer& transfer) {
  transfer.address7 = address7_;
  transfer.write_data = tx_;
  transfer.read_data = rx_;
  transfer.write_length = 1;
  transfer.read_length = 0;
  switch (phase_) {
    case Phase::probe:
      tx_[0] = bmp085_reg::kChipId;
      transfer.read_length = 1;
      break;
    case Phase::reset:
      tx_[0] = bmp085_reg::kSoftReset;
      tx_[1] = bmp085_reg::kSoftResetValue;
      transfer.write_length = 2;
      break;
    case Phase::calibration_block:
      tx_[0] = bmp085_reg::kCalibrationStart;
      transfer.read_length = static_cast<std::uint8_t>(kCalibrationBytes);
      break;
    case Phase::calibration_word:
      tx_[0] = static_cast<std::uint8_t>(bmp085_reg::kCalibrationStart + 2 * calibration_word_);
      transfer.read_length = 2;
      break;
    case Phase::temperature_start:
      tx_[0] = bmp085_reg::kControl;
      tx_[1] = bmp085_reg::kStartTemperature;
      transfer.write_length = 2;
      break;
    case Phase::pressure_start:
      tx_[0] = bmp085_reg::kControl;
      tx_[1] = bmp085_reg::start_pressure(sample_oss_);
      transfer.write_length = 2;
      break;
    case Phase::temperature_check:
    case Phase::pressure_check:
      tx_[0] = bmp085_reg::kControl;
      transfer.read_length = 1;
      break;
    case Phase::temperature_read:
      tx_[0] = bmp085_reg::kResultMsb;
      transfer.read_length = 2;
      break;
    case Phase::pressure_read:
      tx_[0] = bmp085_reg::kResultMsb;
      transfer.read_length = 3;
      break;
    default: break;
  }
  if (transfer.read_length == 0) transfer.read_data = nullptr;
}

bool Bmp085::step_transfer(std::uint32_t now_us) {
  if (!transfer_active_) {
    bsp::I2cTransfer transfer;
    prepare_transfer(transfer);
    transfer_started_us_ = now_us;
    const bsp::I2cStatus status = bus_.start(transfer);
    if (status == bsp::I2cStatus::pending) {
      transfer_active_ = true;
      next_event_us_ = now_us + kPendingPollUs;
      return false;
    }
    on_transfer_done(status, now_us);
    return true;
  }
  const bsp::I2cStatus status = bus_.status();
  if (status == bsp::I2cStatus::pending) {
    if (bsp::time_diff_us(now_us, transfer_started_us_) >=
        static_cast<std::int32_t>(kTransferTimeoutUs)) {
      bus_.abort();  // the bus implementation did not end it: give up on this attempt
      transfer_active_ = false;
      on_transfer_done(bsp::I2cStatus::timeout, now_us);
      return true;
    }
    next_event_us_ = now_us + kPendingPollUs;
    return false;
  }
  transfer_active_ = false;
  on_transfer_done(status, now_us);
  return true;
}

void Bmp085::on_transfer_done(bsp::I2cStatus status, std::uint32_t now_us) {
  if (status == bsp::I2cStatus::ok) {
    on_transfer_ok(now_us);
  } else {
    // `busy` (another master's transfer) counts as a failed attempt too, so it is bounded.
    on_transfer_failed(status, now_us);
  }
}

void Bmp085::add_retry() {
  ++attempts_failed_;
  ++counters_.retries;
  if (state_ == Bmp085State::sampling) {
    sample_.health |= bmp085_health::kRetried;
    if (sample_.retries < 0xFF) ++sample_.retries;
  } else {
    init_health_ |= bmp085_health::kRetried;
  }
}

void Bmp085::on_transfer_failed(bsp::I2cStatus /*status*/, std::uint32_t now_us) {
  if (attempts_failed_ < config_.max_retries) {
    add_retry();  // same phase again: step() starts it at once
    return;
  }
  ++counters_.bus_errors;
  switch (phase_) {
    case Phase::probe:
      ++counters_.probe_failures;
      finish_init(bmp085_health::kBusError);
      break;
    case Phase::reset:
      ++counters_.probe_failures;
      finish_init(bmp085_health::kBusError);
      break;
    case Phase::calibration_block:
      // The block read failed on the bus every time: fall back to one word at a time.
      phase_ = Phase::calibration_word;
      calibration_word_ = 0;
      attempts_failed_ = 0;
      break;
    case Phase::calibration_word:
      ++counters_.calibration_failures;
      finish_init(bmp085_health::kBusError);
      break;
    case Phase::temperature_start:
    case Phase::pressure_start:
      // An ambiguous failure may have started a conversion: keep the chip quiet for it.
      quiet_ = true;
      quiet_until_us_ = now_us + config_.conversion_margin_us +
                        (phase_ == Phase::temperature_start
                             ? bmp085_reg::kTemperatureConversionUs
                             : bmp085_reg::pressure_conversion_us(sample_oss_));
      sample_.health |= bmp085_health::kBusError;
      finish_sample(now_us);
      break;
    default:
      sample_.health |= bmp085_health::kBusError;
      finish_sample(now_us);
      break;
  }
}

void Bmp085::enter_wait(Phase wait_phase, std::uint32_t conversion_us, std::uint32_t now_us) {
  phase_ = wait_phase;
  quiet_ = true;
  quiet_until_us_ = now_us + conversion_us + config_.conversion_margin_us;
  next_event_us_ = quiet_until_us_;
  eoc_seen_ = false;
  conversion_late_ = false;
  late_rechecks_ = 0;
}

void Bmp085::mark_late() {
  sample_.health |= bmp085_health::kLate;
  if (!conversion_late_) {
    conversion_late_ = true;
    ++counters_.late_reads;  // once per late conversion, however many re-checks it takes
  }
}

void Bmp085::on_sco_read(std::uint32_t now_us) {
  const bool temperature = phase_ == Phase::temperature_check;
  attempts_failed_ = 0;
  if ((rx_[0] & bmp085_reg::kControlSco) == 0) {
    // Every start command has bit 5 set (0x2E, 0x34 + (oss << 6)): a clear bit is the chip
    // saying "done", so from now on it is believed when it says "still converting".
    sco_confirmed_ = true;
    phase_ = temperature ? Phase::temperature_read : Phase::pressure_read;
    return;
  }
  if (!sco_confirmed_) {
    // The BMP085 datasheet (rev 1.3) documents only the EOC pin; SCO is a BMP180 register
    // bit. A chip that has never cleared it may simply read back the command written, so its
    // bit 5 says nothing: the datasheet maximum conversion time has passed, which is what the
    // datasheet promises the result by.
    ++counters_.sco_unconfirmed;
    phase_ = temperature ? Phase::temperature_read : Phase::pressure_read;
    return;
  }
  // Still converting: 0xF6..0xF8 hold the previous result. Never read them now.
  mark_late();
  const std::uint32_t recheck_us = now_us + kLateRecheckUs;
  // What the sample still needs after a re-check that finds the conversion done (transfers
  // aside): for the temperature, the whole pressure conversion.
  const std::int64_t needed_after_us =
      temperature ? std::int64_t{bmp085_reg::pressure_conversion_us(sample_oss_)} +
                        config_.conversion_margin_us
                  : 0;
  const std::int64_t left_after_us = bsp::time_diff_us(
      sample_start_us_ + config_.sample_period_us, recheck_us);
  quiet_ = true;
  quiet_until_us_ = recheck_us;
  next_event_us_ = recheck_us;
  // The re-check must come strictly before the next tick (the scheduler's start_sample() at
  // the period end would otherwise abandon the sample as an overrun first).
  if (late_rechecks_ >= kMaxLateRechecks || left_after_us <= needed_after_us) {
    // It would not end in this period: give the sample up as no data. The chip stays quiet
    // until recheck_us; a conversion still running then is restarted by the next sample.
    sample_.health |= bmp085_health::kLate | bmp085_health::kBusError;
    finish_sample(now_us);
    return;
  }
  ++late_rechecks_;
  phase_ = temperature ? Phase::temperature_wait : Phase::pressure_wait;
}

void Bmp085::on_transfer_ok(std::uint32_t now_us) {
  switch (phase_) {
    case Phase::probe:
      if (rx_[0] != bmp085_reg::kChipIdValue) {
        ++counters_.probe_failures;
        finish_init(bmp085_health::kWrongChipId);
        return;
      }
      attempts_failed_ = 0;
      state_ = Bmp085State::calibrating;
      if (config_.soft_reset_on_begin) {
        phase_ = Phase::reset;
      } else {
        phase_ = Phase::calibration_block;
      }
      return;
    case Phase::reset:
      attempts_failed_ = 0;
      phase_ = Phase::calibration_block;
      quiet_ = true;  // the chip restarts: leave it alone for its start-up time
      quiet_until_us_ = now_us + bmp085_reg::kStartUpUs;
      next_event_us_ = quiet_until_us_;
      return;
    case Phase::calibration_block: {
      Bmp085Calibration cal;
      std::uint8_t bytes[kCalibrationBytes];
      for (std::size_t i = 0; i < kCalibrationBytes; ++i) bytes[i] = rx_[i];
      if (parse_calibration(bytes, cal)) {
        calibration_ = cal;
        finish_init(0);
        return;
      }
      // A 0x0000 / 0xFFFF word: the read failed. Retry the block, then read word by word.
      if (attempts_failed_ < config_.max_retries) {
        add_retry();
      } else {
        phase_ = Phase::calibration_word;
        calibration_word_ = 0;
        attempts_failed_ = 0;
      }
      return;
    }
    case Phase::calibration_word: {
      const std::uint16_t word = bmp085_reg::raw_temperature(rx_[0], rx_[1]);  // big-endian
      if (word == 0x0000u || word == 0xFFFFu) {
        if (attempts_failed_ < config_.max_retries) {
          add_retry();
        } else {
          ++counters_.calibration_failures;
          finish_init(bmp085_health::kCalibrationInvalid);
        }
        return;
      }
      calibration_bytes_[2 * calibration_word_] = rx_[0];
      calibration_bytes_[2 * calibration_word_ + 1] = rx_[1];
      attempts_failed_ = 0;
      if (++calibration_word_ < kCalibrationWords) return;
      Bmp085Calibration cal;
      if (parse_calibration(calibration_bytes_, cal)) {
        calibration_ = cal;
        finish_init(0);
      } else {
        ++counters_.calibration_failures;  // cannot happen: every word was checked
        finish_init(bmp085_health::kCalibrationInvalid);
      }
      return;
    }
    case Phase::temperature_start:
      enter_wait(Phase::temperature_wait, bmp085_reg::kTemperatureConversionUs, now_us);
      return;
    case Phase::temperature_check:
    case Phase::pressure_check:
      on_sco_read(now_us);
      return;
    case Phase::temperature_read:
      sample_.ut = bmp085_reg::raw_temperature(rx_[0], rx_[1]);
      sample_.temperature_fresh = true;
      attempts_failed_ = 0;
      phase_ = Phase::pressure_start;
      return;
    case Phase::pressure_start:
      enter_wait(Phase::pressure_wait, bmp085_reg::pressure_conversion_us(sample_oss_), now_us);
      return;
    case Phase::pressure_read:
      sample_.up = bmp085_reg::raw_pressure(rx_[0], rx_[1], rx_[2], sample_oss_);
      finish_sample(now_us);
      return;
    default: return;
  }
}

void Bmp085::finish_init(std::uint16_t failure_health) {
  phase_ = Phase::none;
  init_health_ |= failure_health;
  if (failure_health == 0) {
    calibrated_ = true;
    state_ = Bmp085State::ready;
    samples_until_temperature_ = 0;
  } else {
    calibrated_ = false;
    state_ = Bmp085State::idle;
  }
}

void Bmp085::finish_sample(std::uint32_t /*now_us*/) {
  phase_ = Phase::none;
  state_ = Bmp085State::ready;
  Bmp085Sample& s = sample_;

  // A UT read in this sample replaces the one in force only once it compensates, so that
  // ut_ and temperature_ always belong together.
  if (s.temperature_fresh) {
    Bmp085Temperature t;
    if (compensate_temperature(calibration_, s.ut, t) == CompensationStatus::ok) {
      ut_ = s.ut;
      temperature_ = t;
      have_temperature_ = true;
    } else {
      have_temperature_ = false;  // the maths refused this UT: read a new one next sample
      samples_until_temperature_ = 0;
      s.health |= bmp085_health::kCompensationError;
      deliver(s);
      return;
    }
  } else {
    s.ut = ut_;
    if (temperature_due_) {
      samples_until_temperature_ = 0;  // the temperature read failed: try again next sample
    }
  }
  if (s.health & bmp085_health::kBusError) {
    deliver(s);
    return;
  }

  // Stuck: the same UP stuck_after_samples times in a row (one event per episode).
  if (have_last_up_ && s.up == last_up_) {
    if (same_up_count_ < 0xFFFF) ++same_up_count_;
  } else {
    same_up_count_ = 1;
    stuck_reported_ = false;
  }
  have_last_up_ = true;
  last_up_ = s.up;
  if (config_.stuck_after_samples != 0 && same_up_count_ >= config_.stuck_after_samples) {
    s.health |= bmp085_health::kStuck;
    if (!stuck_reported_) {
      ++counters_.stuck_events;
      stuck_reported_ = true;
    }
  }

  std::int32_t pressure_pa = 0;
  if (compensate_pressure(calibration_, temperature_, s.up, sample_oss_, pressure_pa) !=
          CompensationStatus::ok) {
    s.health |= bmp085_health::kCompensationError;
    deliver(s);
    return;
  }
  s.reading.temperature_dc = temperature_.temperature_dc;
  s.reading.pressure_pa = pressure_pa;
  if (pressure_pa < kMinPressurePa || pressure_pa > kMaxPressurePa ||
      temperature_.temperature_dc < kMinTemperatureDc ||
      temperature_.temperature_dc > kMaxTemperatureDc) {
    s.health |= bmp085_health::kOutOfRange;
    ++counters_.out_of_range;
  }
  deliver(s);
}

void Bmp085::deliver(const Bmp085Sample& sample) {
  if (delivered_count_ == kDeliveryQueueLength) {
    // A caller that does not take its samples loses the oldest, counted.
    delivered_first_ = static_cast<std::uint8_t>((delivered_first_ + 1) % kDeliveryQueueLength);
    --delivered_count_;
    ++counters_.samples_lost;
  }
  Bmp085Sample& slot =
      delivered_[(delivered_first_ + delivered_count_) % kDeliveryQueueLength];
  slot = sample;
  if (slot.health & bmp085_health::kNoData) {
    slot.reading.temperature_dc = kInvalidReading;
    slot.reading.pressure_pa = kInvalidReading;
  }
  ++delivered_count_;
}

Bmp085Sample Bmp085::take_sample() {
  if (delivered_count_ == 0) {
    // Nothing delivered (a caller's error): answered with a sample that carries no data.
    Bmp085Sample none;
    none.health = bmp085_health::kNotReady;
    none.reading.temperature_dc = kInvalidReading;
    none.reading.pressure_pa = kInvalidReading;
    return none;
  }
  const Bmp085Sample sample = delivered_[delivered_first_];
  delivered_first_ = static_cast<std::uint8_t>((delivered_first_ + 1) % kDeliveryQueueLength);
  --delivered_count_;
  return sample;
}

}  // namespace wimu::drivers
