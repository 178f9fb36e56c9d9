// BMP085 calibration coefficients (datasheet rev 1.3, section 3.4): 11 big-endian 16-bit words
// in EEPROM at 0xAA..0xBF. AC4, AC5 and AC6 are unsigned, the others signed.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::drivers {

struct Bmp085Calibration {
  std::int16_t ac1 = 0;
  std::int16_t ac2 = 0;
  std::int16_t ac3 = 0;
  std::uint16_t ac4 = 0;
  std::uint16_t ac5 = 0;
  std::uint16_t ac6 = 0;
  std::int16_t b1 = 0;
  std::int16_t b2 = 0;
  std::int16_t mb = 0;
  std::int16_t mc = 0;
  std::int16_t md = 0;
};

inline constexpr std::size_t kCalibrationWords = 11;
inline constexpr std::size_t kCalibrationBytes = 22;

// The datasheet's example unit (section 3.5), used as the default of the simulator.
inline constexpr Bmp085Calibration kDatasheetCalibration{408,  -72,  -14383, 32741, 32757, 23153,
                                                         6190, 4,    -32768, -8711, 2868};

// Words in EEPROM order (AC1..MD) as raw 16-bit values.
void calibration_to_words(const Bmp085Calibration& cal, std::uint16_t (&words)[kCalibrationWords]);
Bmp085Calibration calibration_from_words(const std::uint16_t (&words)[kCalibrationWords]);

// A calibration read is good when no word is 0x0000 or 0xFFFF (datasheet: such a word means
// the communication failed). Returns the index (0..10) of the first bad word, or -1.
[[nodiscard]] int first_invalid_calibration_word(const std::uint16_t (&words)[kCalibrationWords]);
[[nodiscard]] bool is_valid(const Bmp085Calibration& cal);

// Parses the 22 bytes read from 0xAA (big-endian words). False, and `out` untouched, when a
// word is invalid.
bool parse_calibration(const std::uint8_t (&bytes)[kCalibrationBytes], Bmp085Calibration& out);

}  // namespace wimu::drivers
