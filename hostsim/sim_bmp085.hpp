// A register-level Bosch BMP085 (datasheet rev 1.3; see docs/reference/bmp085.md) for the
// simulated I2C bus.
//   0xAA..0xBF  calibration EEPROM, 11 big-endian words from a configurable Bmp085Calibration
//   0xD0        chip id 0x55;  0xD1 version (configurable)
//   0xE0        soft reset: writing 0xB6 resets control and result registers, drops a running
//               conversion
//   0xF4        control: 0x2E starts a temperature conversion, 0x34 + (oss << 6) a pressure
//               conversion; reads back the value written, with SCO (bit 5) set until the
//               conversion ends (a chip with implements_sco = false, as a BMP085 may be: the
//               datasheet rev 1.3 documents only the EOC pin, reads back exactly the value
//               written, bit 5 included, forever); other values are stored and start nothing
//   0xF6..0xF8  result MSB, LSB, XLSB (UP << (8 - oss) over the three bytes; UT in MSB/LSB)
// Reads and writes auto-increment the register pointer (the first written byte sets it).
// A conversion ends at the datasheet's maximum time (4.5 ms temperature; 4.5/7.5/13.5/25.5 ms
// pressure) after the write that started it, plus any `late` fault. Until then the result
// registers hold the previous result: an early read is STALE, as on the chip. The result is
// computed when the conversion starts, from the true temperature and pressure at that instant
// (+ the noise model for pressure), by inverting the driver's compensation
// (hostsim/bmp085_inversion.hpp). Traffic during a conversion is counted, never corrupts.
// Faults (hostsim/fault_plan.hpp) handled here: disappear, calword, late, frozen.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "drivers/bmp085/bmp085_calibration.hpp"
#include "hostsim/fault_plan.hpp"
#include "hostsim/noise_model.hpp"
#include "hostsim/scenario.hpp"
#include "hostsim/sim_i2c_bus.hpp"
#include "hostsim/virtual_clock.hpp"

namespace wimu::hostsim {

struct SimBmp085Config {
  drivers::Bmp085Calibration calibration = drivers::kDatasheetCalibration;
  std::uint8_t version = 0x01;
  bool noise_enabled = true;
  NoiseParameters noise{};
  std::uint64_t noise_seed = 1;
  // SCO (0xF4 bit 5) reads 1 while converting and 0 after, as the BMP180 datasheet documents.
  // false: 0xF4 reads back the command written (every start command has bit 5 set).
  bool implements_sco = true;
};

struct SimBmp085Counters {
  std::uint32_t temperature_conversions = 0;
  std::uint32_t pressure_conversions = 0;
  std::uint32_t stale_result_reads = 0;        // a result byte read while converting
  std::uint32_t traffic_during_conversion = 0; // any transfer while converting
  std::uint32_t restarted_conversions = 0;     // a conversion started over a running one
  std::uint32_t soft_resets = 0;
  std::uint32_t power_cycles = 0;              // came back after a `disappear` window
  std::uint32_t late_conversions = 0;
  std::uint32_t frozen_conversions = 0;
  std::uint32_t out_of_range = 0;              // target not representable: the ADC clipped
};

// The last conversion the chip started, for tests and for the truth/debug output.
struct SimBmp085Conversion {
  bool pressure = false;
  std::uint8_t oss = 0;
  double start_s = 0.0;
  std::uint64_t end_us = 0;
  double temperature_c = 0.0;       // true
  double true_pressure_pa = 0.0;
  double target_pressure_pa = 0.0;  // true + noise (what UP encodes)
  NoiseComponents noise{};
  std::uint16_t ut = 0;             // the chip's temperature reading at that instant
  std::uint32_t up = 0;             // valid when `pressure`
};

class SimBmp085 final : public SimI2cDevice {
 public:
  static constexpr std::uint8_t kAddress7 = 0x77;
  using Truth = std::function<TruthSample(double t_s)>;

  SimBmp085(const VirtualClock& clock, Truth truth, const SimBmp085Config& config = {});

  void set_faults(const FaultPlan* plan) { faults_ = plan; }

  bool acknowledges_address() override;
  bsp::I2cStatus on_transfer(const std::uint8_t* write_data, std::uint8_t write_length,
                             std::uint8_t* read_data, std::uint8_t read_length) override;

  // When the running conversion ends (for a loop that advances time event by event).
  [[nodiscard]] bool next_event_us(std::uint64_t& t_us) const;
  [[nodiscard]] bool converting() const;

  [[nodiscard]] const SimBmp085Counters& counters() const { return counters_; }
  [[nodiscard]] const SimBmp085Conversion& last_conversion() const { return last_; }
  [[nodiscard]] const drivers::Bmp085Calibration& calibration() const { return config_.calibration; }

 private:
  void reset_registers();
  void complete_if_due();
  bool start_conversion(std::uint8_t command);  // false: not a conversion command
  [[nodiscard]] std::uint8_t read_register(std::uint8_t reg);
  void write_register(std::uint8_t reg, std::uint8_t value);

  const VirtualClock& clock_;
  Truth truth_;
  SimBmp085Config config_;
  PressureNoise noise_;
  const FaultPlan* faults_ = nullptr;

  std::uint8_t pointer_ = 0;
  std::uint8_t control_ = 0;
  std::array<std::uint8_t, 3> result_{};
  std::array<std::uint8_t, 3> pending_result_{};
  bool converting_ = false;
  std::uint64_t conversion_end_us_ = 0;
  bool absent_ = false;
  bool have_unfrozen_up_ = false;
  std::uint32_t unfrozen_up_ = 0;
  std::uint8_t unfrozen_oss_ = 0;
  std::array<double, 4> step_pa_{};  // UP step per oss at the operating point (0 = unknown)
  SimBmp085Counters counters_{};
  SimBmp085Conversion last_{};
};

}  // namespace wimu::hostsim
