#include "drivers/bmp085/bmp085_calibration.hpp"

namespace wimu::drivers {

void calibration_to_words(const Bmp085Calibration& cal,
                          std::uint16_t (&words)[kCalibrationWords]) {
  // int16 -> uint16 is the modular conversion (well defined): the raw EEPROM bit pattern.
  words[0] = static_cast<std::uint16_t>(cal.ac1);
  words[1] = static_cast<std::uint16_t>(cal.ac2);
  words[2] = static_cast<std::uint16_t>(cal.ac3);
  words[3] = cal.ac4;
  words[4] = cal.ac5;
  words[5] = cal.ac6;
  words[6] = static_cast<std::uint16_t>(cal.b1);
  words[7] = static_cast<std::uint16_t>(cal.b2);
  words[8] = static_cast<std::uint16_t>(cal.mb);
  words[9] = static_cast<std::uint16_t>(cal.mc);
  words[10] = static_cast<std::uint16_t>(cal.md);
}

namespace {
// uint16 -> int16 without relying on the implementation-defined narrowing conversion of
// values above 0x7FFF (which C++17 leaves to the compiler).
constexpr std::int16_t to_signed(std::uint16_t word) {
  return word < 0x8000u ? static_cast<std::int16_t>(word)
                        : static_cast<std::int16_t>(static_cast<std::int32_t>(word) - 0x10000);
}
static_assert(to_signed(0x8000u) == -32768 && to_signed(0xFFFFu) == -1 &&
              to_signed(0x7FFFu) == 32767);
}  // namespace

Bmp085Calibration calibration_from_words(const std::uint16_t (&words)[kCalibrationWords]) {
  Bmp085Calibration cal;
  cal.ac1 = to_signed(words[0]);
  cal.ac2 = to_signed(words[1]);
  cal.ac3 = to_signed(words[2]);
  cal.ac4 = words[3];
  cal.ac5 = words[4];
  cal.ac6 = words[5];
  cal.b1 = to_signed(words[6]);
  cal.b2 = to_signed(words[7]);
  cal.mb = to_signed(words[8]);
  cal.mc = to_signed(words[9]);
  cal.md = to_signed(words[10]);
  return cal;
}

int first_invalid_calibration_word(const std::uint16_t (&words)[kCalibrationWords]) {
  for (std::size_t i = 0; i < kCalibrationWords; ++i) {
    if (words[i] == 0x0000u || words[i] == 0xFFFFu) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool is_valid(const Bmp085Calibration& cal) {
  std::uint16_t words[kCalibrationWords];
  calibration_to_words(cal, words);
  return first_invalid_calibration_word(words) < 0;
}

bool parse_calibration(const std::uint8_t (&bytes)[kCalibrationBytes], Bmp085Calibration& out) {
  std::uint16_t words[kCalibrationWords];
  for (std::size_t i = 0; i < kCalibrationWords; ++i) {
    // Big-endian: the MSB is at the lower address (AC1 MSB at 0xAA).
    words[i] = static_cast<std::uint16_t>((static_cast<unsigned>(bytes[2 * i]) << 8) |
                                          bytes[2 * i + 1]);
  }
  if (first_invalid_calibration_word(words) >= 0) {
    return false;
  }
  out = calibration_from_words(words);
  return true;
}

}  // namespace wimu::drivers
