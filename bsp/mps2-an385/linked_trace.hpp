// A raw BMP085 trace linked into the image: what the recorded-data board plays back. The
// definition is generated at build time (trace/raw_csv_to_cpp.py) from a committed raw CSV
// (docs: "Raw CSV" in the file contract: calibration comment + t_s,oss,ut,up), so the image
// carries exactly the readings the PC replays.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/recorded/recorded_bmp085_bus.hpp"

namespace wimu::bsp::mps2 {

// One row {ut, up, oss}: the recorded bus's own sample type, so the table the generator emits
// is handed to bsp/recorded's RecordedBmp085Bus as it is (pointer + count, never copied).
using LinkedTraceRow = wimu::bsp::RecordedBmp085Sample;

struct LinkedTrace {
  const LinkedTraceRow* rows;
  std::size_t count;
  // EEPROM order AC1..MD, as the raw 16-bit words the chip would return.
  std::uint16_t calibration_words[11];
  const char* source_name;  // the CSV the table was generated from (file name only)
};

// Defined by the generated source of the image.
extern const LinkedTrace kLinkedTrace;

}  // namespace wimu::bsp::mps2
