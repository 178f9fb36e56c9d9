// The emulated board's I2C bus: bsp/recorded's BMP085 playback over the raw trace linked into
// the image (linked_trace.hpp). The application's real driver talks to it exactly as it would
// to the chip, so the image runs the same code path as `wimu replay` on the PC.
#pragma once

#include "bsp/i2c_bus.hpp"
#include "bsp/mps2-an385/linked_trace.hpp"
#include "bsp/recorded/recorded_bmp085_bus.hpp"

namespace wimu::bsp::mps2 {

class RecordedBus {
 public:
  explicit RecordedBus(const LinkedTrace& trace)
      : bus_{trace.calibration_words, trace.rows, trace.count} {}

  [[nodiscard]] I2cBus& i2c() { return bus_; }
  [[nodiscard]] const RecordedBmp085Bus& recorded() const { return bus_; }

 private:
  RecordedBmp085Bus bus_;
};

}  // namespace wimu::bsp::mps2
