// BMP085 compensation: the datasheet's integer algorithm (rev 1.3, figure 4), as pure
// functions. Defined (no undefined behaviour, no trap) for every UT in 0..65535, every UP in
// 0..2^(16+oss)-1 and every calibration that passes is_valid(); the inputs for which the
// algorithm would divide by zero come back as an error, never as a number.
#pragma once

#include <cstdint>

#include "drivers/bmp085/bmp085_calibration.hpp"

namespace wimu::drivers {

enum class CompensationStatus : std::uint8_t {
  ok = 0,
  temperature_divisor_zero,  // X1 + MD == 0 for this UT
  pressure_divisor_zero,     // B4 == 0 for this UT
  oss_out_of_range,          // oss > 3
  up_out_of_range,           // UP >= 2^(16 + oss)
  // Added by the driver: the pressure does not fit 32 bits (only for extreme calibrations far
  // from any real unit), or a Bmp085Temperature whose b5 compensate_temperature() cannot make.
  result_out_of_range,
};

[[nodiscard]] const char* to_string(CompensationStatus status);

// The temperature half: B5 is what the pressure half needs; it changes only when UT does, so
// the acquisition computes it once per temperature reading.
struct Bmp085Temperature {
  std::int32_t b5 = 0;
  std::int32_t temperature_dc = 0;  // 0.1 degC
};

struct Bmp085Reading {
  std::int32_t temperature_dc = 0;  // 0.1 degC
  std::int32_t pressure_pa = 0;     // Pa
};

CompensationStatus compensate_temperature(const Bmp085Calibration& cal, std::uint16_t ut,
                                          Bmp085Temperature& out);
CompensationStatus compensate_pressure(const Bmp085Calibration& cal,
                                       const Bmp085Temperature& temperature, std::uint32_t up,
                                       std::uint8_t oss, std::int32_t& pressure_pa);
// On any status but ok the output is left untouched: check the status, never the number.
// Both halves: what `wimu compensate` and the replay call.
CompensationStatus compensate(const Bmp085Calibration& cal, std::uint16_t ut, std::uint32_t up,
                              std::uint8_t oss, Bmp085Reading& out);

}  // namespace wimu::drivers
