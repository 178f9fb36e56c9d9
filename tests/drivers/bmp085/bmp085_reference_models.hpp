// Two models of the BMP085 compensation written for the tests only, from the datasheet (rev
// 1.3, figure 4), sharing no code with drivers/:
//
// - reference_exact(): the datasheet's integer algorithm with 128-bit integers, so nothing can
//   overflow anywhere in the input domain. `>>` is written out as a floor division and C's
//   truncating division explicitly, so it does not depend on the implementation-defined shift
//   the driver relies on. The datasheet's unsigned 32-bit steps (B4, B7, p) are reduced modulo
//   2^32 explicitly. Equal to the driver bit for bit is the claim the domain sweeps check.
// - reference_double(): the same formulas in real arithmetic: every shift an exact division,
//   the rounding offsets (+8 of T, +2 of B3 and X3) dropped because they only round. What the
//   integer algorithm approximates; the sweeps state and hold the distance to it.
#pragma once

#include <cstdint>

#include "drivers/bmp085/bmp085_calibration.hpp"

namespace wimu::drivers::test {

enum class ExactStatus { ok, temperature_divisor_zero, pressure_divisor_zero };

struct ExactResult {
  ExactStatus status = ExactStatus::ok;
  __int128 b5 = 0;
  __int128 temperature_dc = 0;
  __int128 pressure_pa = 0;  // meaningful when status == ok; may exceed 32 bits
};

ExactResult reference_exact(const Bmp085Calibration& cal, std::uint32_t ut, std::uint32_t up,
                            unsigned oss);

struct DoubleResult {
  double b5 = 0;
  double temperature_dc = 0;  // 0.1 degC, not rounded
  double pressure_pa = 0;
};

DoubleResult reference_double(const Bmp085Calibration& cal, double ut, double up, unsigned oss);

// Published calibration sets (facts used as data): the datasheet's example unit, the one of
// wmrx00.sourceforge.net/Arduino/BMP085-Calcs.pdf and a unit quoted in modm's BMP085 test.
inline constexpr Bmp085Calibration kWmrx00Calibration{7911, -934,  -14306, 31567, 25671, 18974,
                                                      5498, 46,    -32768, -11075, 2432};
inline constexpr Bmp085Calibration kModmUnitCalibration{6805, -1014, -14733, 33868, 24983, 18496,
                                                        6515, 33,    -32768, -11786, 2830};

}  // namespace wimu::drivers::test
