#include "hostsim/sim_bmp085.hpp"

#include <utility>

#include "drivers/bmp085/bmp085_compensation.hpp"
#include "drivers/bmp085/bmp085_registers.hpp"
#include "hostsim/bmp085_inversion.hpp"
#include "hostsim/isa_atmosphere.hpp"

namespace wimu::hostsim {

namespace reg = drivers::bmp085_reg;

SimBmp085::SimBmp085(const VirtualClock& clock, Truth truth, const SimBmp085Config& config)
    : clock_(clock),
      truth_(std::move(truth)),
      config_(config),
      noise_(config.noise, config.noise_seed) {
  reset_registers();
}

void SimBmp085::reset_registers() {
  control_ = 0x00;
  result_ = {0x80, 0x00, 0x00};  // datasheet (BMP180) reset values of out_msb/lsb/xlsb
  converting_ = false;
  pointer_ = 0;
}

bool SimBmp085::acknowledges_address() {
  const bool gone = faults_ != nullptr && faults_->disappeared_at(clock_.now_s());
  if (gone) {
    absent_ = true;
    return false;
  }
  if (absent_) {
    // Back after a loss of contact: the chip was power-cycled; the EEPROM is kept.
    absent_ = false;
    ++counters_.power_cycles;
    reset_registers();
  }
  return true;
}

bool SimBmp085::converting() const {
  return converting_ && clock_.now_us64() < conversion_end_us_;
}

bool SimBmp085::next_event_us(std::uint64_t& t_us) const {
  if (!converting_) return false;
  t_us = conversion_end_us_;
  return true;
}

void SimBmp085::complete_if_due() {
  if (converting_ && clock_.now_us64() >= conversion_end_us_) {
    result_ = pending_result_;
    converting_ = false;
    if (config_.implements_sco) {
      control_ = static_cast<std::uint8_t>(control_ & ~reg::kControlSco);
    }
  }
}

bool SimBmp085::start_conversion(std::uint8_t command) {
  const bool is_temperature = command == reg::kStartTemperature;
  const auto oss = static_cast<std::uint8_t>(command >> 6);
  if (!is_temperature && command != reg::start_pressure(oss)) return false;
  if (converting_) ++counters_.restarted_conversions;

  const double t_s = clock_.now_s();
  const TruthSample truth = truth_(t_s);
  const drivers::Bmp085Calibration& cal = config_.calibration;
  SimBmp085Conversion c;
  c.pressure = !is_temperature;
  c.oss = is_temperature ? 0 : oss;
  c.start_s = t_s;
  c.temperature_c = truth.temperature_c;
  c.true_pressure_pa = truth.pressure_pa;
  c.target_pressure_pa = truth.pressure_pa;
  if (!invert_temperature(cal, truth.temperature_c, c.ut)) {
    ++counters_.out_of_range;
    c.ut = truth.temperature_c > 25.0 ? 0xFFFF : 0;
  }
  std::uint32_t duration_us = reg::kTemperatureConversionUs;
  if (is_temperature) {
    ++counters_.temperature_conversions;
    pending_result_ = {static_cast<std::uint8_t>(c.ut >> 8), static_cast<std::uint8_t>(c.ut & 0xFF),
                       0x00};
  } else {
    ++counters_.pressure_conversions;
    duration_us = reg::pressure_conversion_us(oss);
    // Drawn for every pressure conversion, faults or not, so faults never shift the noise.
    const double step = step_pa_[oss];
    c.noise = config_.noise_enabled
                  ? noise_.sample_m(t_s, oss, step / isa::pa_per_metre(truth.pressure_pa))
                  : NoiseComponents{};
    c.target_pressure_pa = truth.pressure_pa - c.noise.total_m() * isa::pa_per_metre(truth.pressure_pa);
    const std::uint32_t max_up = (std::uint32_t{1} << (16u + oss)) - 1u;
    if (!invert_pressure(cal, c.ut, oss, c.target_pressure_pa, c.up)) {
      ++counters_.out_of_range;
      drivers::Bmp085Reading top{};
      const bool above = drivers::compensate(cal, c.ut, max_up, oss, top) ==
                             drivers::CompensationStatus::ok &&
                         c.target_pressure_pa > top.pressure_pa;
      c.up = above ? max_up : 0u;
    } else if (step == 0.0) {
      step_pa_[oss] = pressure_step_pa(cal, c.ut, oss, c.up);
    }
    if (faults_ != nullptr && faults_->frozen_at(t_s) && have_unfrozen_up_) {
      ++counters_.frozen_conversions;
      // The reading stops changing: the last UP before the freeze (in this oss's scale).
      c.up = oss >= unfrozen_oss_ ? unfrozen_up_ << (oss - unfrozen_oss_)
                                  : unfrozen_up_ >> (unfrozen_oss_ - oss);
    } else {
      have_unfrozen_up_ = true;
      unfrozen_up_ = c.up;
      unfrozen_oss_ = oss;
    }
    const std::uint32_t raw = c.up << (8u - oss);
    pending_result_ = {static_cast<std::uint8_t>(raw >> 16), static_cast<std::uint8_t>(raw >> 8),
                       static_cast<std::uint8_t>(raw & 0xFF)};
  }
  const std::uint32_t extra_us = faults_ != nullptr ? faults_->late_extra_us(t_s) : 0u;
  if (extra_us > 0) ++counters_.late_conversions;
  c.end_us = clock_.now_us64() + duration_us + extra_us;
  conversion_end_us_ = c.end_us;
  converting_ = true;
  control_ = config_.implements_sco ? static_cast<std::uint8_t>(command | reg::kControlSco)
                                     : command;
  last_ = c;
  return true;
}

std::uint8_t SimBmp085::read_register(std::uint8_t r) {
  if (r >= reg::kCalibrationStart && r < reg::kCalibrationStart + drivers::kCalibrationBytes) {
    std::uint16_t words[drivers::kCalibrationWords];
    drivers::calibration_to_words(config_.calibration, words);
    const auto index = static_cast<std::uint8_t>((r - reg::kCalibrationStart) / 2);
    std::uint16_t word = words[index];
    if (faults_ != nullptr) faults_->calibration_word_at(clock_.now_s(), index, word);
    const bool msb = ((r - reg::kCalibrationStart) % 2) == 0;
    return static_cast<std::uint8_t>(msb ? word >> 8 : word & 0xFF);
  }
  switch (r) {
    case reg::kChipId: return reg::kChipIdValue;
    case reg::kVersion: return config_.version;
    case reg::kControl: return control_;
    case reg::kResultMsb:
    case reg::kResultMsb + 1:
    case reg::kResultMsb + 2:
      if (converting_) ++counters_.stale_result_reads;
      return result_[static_cast<std::size_t>(r - reg::kResultMsb)];
    default: return 0x00;
  }
}

void SimBmp085::write_register(std::uint8_t r, std::uint8_t value) {
  if (r == reg::kControl) {
    if (!start_conversion(value)) control_ = value;  // stored; starts nothing
  } else if (r == reg::kSoftReset && value == reg::kSoftResetValue) {
    ++counters_.soft_resets;
    reset_registers();
  }
  // Everything else (EEPROM, id, results) is read-only: the write is ignored.
}

bsp::I2cStatus SimBmp085::on_transfer(const std::uint8_t* write_data, std::uint8_t write_length,
                                      std::uint8_t* read_data, std::uint8_t read_length) {
  complete_if_due();
  if (converting_) ++counters_.traffic_during_conversion;
  if (write_length > 0) {
    pointer_ = write_data[0];
    for (std::uint8_t i = 1; i < write_length; ++i) {
      write_register(pointer_, write_data[i]);
      pointer_ = static_cast<std::uint8_t>(pointer_ + 1);
    }
  }
  for (std::uint8_t i = 0; i < read_length; ++i) {
    read_data[i] = read_register(pointer_);
    pointer_ = static_cast<std::uint8_t>(pointer_ + 1);
  }
  return bsp::I2cStatus::ok;
}

}  // namespace wimu::hostsim
