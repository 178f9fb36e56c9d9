#include "bsp/recorded/recorded_bmp085_bus.hpp"

namespace wimu::bsp {
namespace {

// The chip's register map (datasheet rev 1.3). Repeated here rather than taken from drivers/:
// bsp/ depends on nothing above it.
constexpr std::uint8_t kCalibrationStart = 0xAA;
constexpr std::uint8_t kCalibrationEnd = 0xBF;
constexpr std::uint8_t kChipId = 0xD0;
constexpr std::uint8_t kVersion = 0xD1;
constexpr std::uint8_t kSoftReset = 0xE0;
constexpr std::uint8_t kControl = 0xF4;
constexpr std::uint8_t kResultMsb = 0xF6;
constexpr std::uint8_t kChipIdValue = 0x55;
constexpr std::uint8_t kVersionValue = 0x01;
constexpr std::uint8_t kSoftResetValue = 0xB6;
constexpr std::uint8_t kStartTemperature = 0x2E;
constexpr std::uint8_t kScoBit = 1u << 5;

constexpr bool is_pressure_command(std::uint8_t value) { return (value & 0x3Fu) == 0x34u; }

}  // namespace

RecordedBmp085Bus::RecordedBmp085Bus(const std::uint16_t (&calibration_words)[kCalibrationWords],
                                     const RecordedBmp085Sample* samples, std::size_t count,
                                     std::uint8_t address7)
    : samples_(samples), count_(samples == nullptr ? 0 : count), address7_(address7) {
  for (std::size_t i = 0; i < kCalibrationWords; ++i) calibration_[i] = calibration_words[i];
}

void RecordedBmp085Bus::reset_registers() {
  control_ = 0;
  result_[0] = 0x80;
  result_[1] = 0x00;
  result_[2] = 0x00;
}

void RecordedBmp085Bus::rewind() {
  next_sample_ = 0;
  pointer_ = 0;
  reset_registers();
}

std::uint8_t RecordedBmp085Bus::read_register(std::uint8_t reg) const {
  if (reg >= kCalibrationStart && reg <= kCalibrationEnd) {
    const unsigned offset = static_cast<unsigned>(reg - kCalibrationStart);
    const std::uint16_t word = calibration_[offset / 2u];
    return static_cast<std::uint8_t>((offset % 2u) == 0u ? word >> 8 : word & 0xFFu);
  }
  switch (reg) {
    case kChipId: return kChipIdValue;
    case kVersion: return kVersionValue;
    case kControl: return static_cast<std::uint8_t>(control_ & ~kScoBit);  // always finished
    case kResultMsb: return result_[0];
    case kResultMsb + 1: return result_[1];
    case kResultMsb + 2: return result_[2];
    default: return 0x00;
  }
}

bool RecordedBmp085Bus::write_register(std::uint8_t reg, std::uint8_t value) {
  if (reg == kSoftReset) {
    if (value == kSoftResetValue) reset_registers();
    return true;
  }
  if (reg != kControl) return true;  // read-only registers ignore writes
  if (value == kStartTemperature) {
    control_ = value;
    const std::size_t index = next_sample_ < count_ ? next_sample_ : (count_ > 0 ? count_ - 1 : 0);
    const std::uint16_t ut = count_ > 0 ? samples_[index].ut : 0;
    result_[0] = static_cast<std::uint8_t>(ut >> 8);
    result_[1] = static_cast<std::uint8_t>(ut & 0xFFu);
    result_[2] = 0;
    ++counters_.temperature_conversions;
    return true;
  }
  if (is_pressure_command(value)) {
    if (next_sample_ >= count_) {
      ++counters_.conversions_after_end;
      return false;
    }
    control_ = value;
    const std::uint8_t oss = static_cast<std::uint8_t>(value >> 6);
    const RecordedBmp085Sample& s = samples_[next_sample_++];
    if (s.oss != oss) ++counters_.oss_mismatches;
    const std::uint32_t raw = s.up << (8u - oss);
    result_[0] = static_cast<std::uint8_t>((raw >> 16) & 0xFFu);
    result_[1] = static_cast<std::uint8_t>((raw >> 8) & 0xFFu);
    result_[2] = static_cast<std::uint8_t>(raw & 0xFFu);
    ++counters_.pressure_conversions;
    return true;
  }
  control_ = value;  // any other value is stored and starts nothing
  return true;
}

I2cStatus RecordedBmp085Bus::start(const I2cTransfer& transfer) {
  ++counters_.transfers;
  if ((transfer.write_length > 0 && transfer.write_data == nullptr) ||
      (transfer.read_length > 0 && transfer.read_data == nullptr)) {
    ++counters_.malformed;
    status_ = I2cStatus::bus_error;
    return status_;
  }
  if (transfer.address7 != address7_) {
    ++counters_.address_nacks;
    status_ = I2cStatus::address_nack;
    return status_;
  }
  if (transfer.write_length > 0) {
    pointer_ = transfer.write_data[0];
    for (std::uint8_t i = 1; i < transfer.write_length; ++i) {
      if (!write_register(pointer_, transfer.write_data[i])) {
        status_ = I2cStatus::data_nack;
        return status_;
      }
      pointer_ = static_cast<std::uint8_t>(pointer_ + 1u);
    }
  }
  for (std::uint8_t i = 0; i < transfer.read_length; ++i) {
    transfer.read_data[i] = read_register(pointer_);
    pointer_ = static_cast<std::uint8_t>(pointer_ + 1u);
  }
  status_ = I2cStatus::ok;
  return status_;
}

}  // namespace wimu::bsp
