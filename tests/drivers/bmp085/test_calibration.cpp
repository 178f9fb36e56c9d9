// Calibration parsing and validation (datasheet section 3.4: 11 big-endian words at 0xAA,
// AC4..AC6 unsigned; a word of 0x0000 or 0xFFFF means the read failed).
#include <gtest/gtest.h>

#include <cstdint>

#include "drivers/bmp085/bmp085_calibration.hpp"

namespace wimu::drivers {
namespace {

// The datasheet example unit's EEPROM, written out by hand in bytes (two's complement of the
// negative coefficients: -72 = 0xFFB8, -14383 = 0xC7D1, -32768 = 0x8000, -8711 = 0xDDF9).
constexpr std::uint8_t kDatasheetBytes[kCalibrationBytes] = {
    0x01, 0x98,  // AC1 408
    0xFF, 0xB8,  // AC2 -72
    0xC7, 0xD1,  // AC3 -14383
    0x7F, 0xE5,  // AC4 32741
    0x7F, 0xF5,  // AC5 32757
    0x5A, 0x71,  // AC6 23153
    0x18, 0x2E,  // B1 6190
    0x00, 0x04,  // B2 4
    0x80, 0x00,  // MB -32768
    0xDD, 0xF9,  // MC -8711
    0x0B, 0x34,  // MD 2868
};

void expect_equal(const Bmp085Calibration& a, const Bmp085Calibration& b) {
  EXPECT_EQ(a.ac1, b.ac1);
  EXPECT_EQ(a.ac2, b.ac2);
  EXPECT_EQ(a.ac3, b.ac3);
  EXPECT_EQ(a.ac4, b.ac4);
  EXPECT_EQ(a.ac5, b.ac5);
  EXPECT_EQ(a.ac6, b.ac6);
  EXPECT_EQ(a.b1, b.b1);
  EXPECT_EQ(a.b2, b.b2);
  EXPECT_EQ(a.mb, b.mb);
  EXPECT_EQ(a.mc, b.mc);
  EXPECT_EQ(a.md, b.md);
}

TEST(Bmp085Calibration, ParsesTheDatasheetUnitBigEndian) {
  Bmp085Calibration cal;
  ASSERT_TRUE(parse_calibration(kDatasheetBytes, cal));
  expect_equal(cal, kDatasheetCalibration);
  EXPECT_TRUE(is_valid(cal));
}

TEST(Bmp085Calibration, Ac4To6AreUnsigned) {
  std::uint8_t bytes[kCalibrationBytes];
  for (std::size_t i = 0; i < kCalibrationBytes; ++i) bytes[i] = kDatasheetBytes[i];
  bytes[6] = 0x80;  // AC4 = 0x8000 + 0xE5
  bytes[8] = 0xC0;  // AC5 = 0xC0F5
  bytes[10] = 0xFA;  // AC6 = 0xFA71
  bytes[0] = 0x81;  // AC1 = 0x8198 -> signed
  Bmp085Calibration cal;
  ASSERT_TRUE(parse_calibration(bytes, cal));
  EXPECT_EQ(cal.ac4, 0x80E5u);
  EXPECT_EQ(cal.ac5, 0xC0F5u);
  EXPECT_EQ(cal.ac6, 0xFA71u);
  EXPECT_EQ(cal.ac1, 0x8198 - 0x10000);
}

TEST(Bmp085Calibration, RejectsEveryWordOf0000OrFFFF) {
  for (std::size_t word = 0; word < kCalibrationWords; ++word) {
    for (std::uint8_t fill : {std::uint8_t{0x00}, std::uint8_t{0xFF}}) {
      std::uint8_t bytes[kCalibrationBytes];
      for (std::size_t i = 0; i < kCalibrationBytes; ++i) bytes[i] = kDatasheetBytes[i];
      bytes[2 * word] = fill;
      bytes[2 * word + 1] = fill;
      Bmp085Calibration cal = kDatasheetCalibration;
      cal.ac1 = 1;  // marker: must stay untouched on failure
      EXPECT_FALSE(parse_calibration(bytes, cal)) << "word " << word;
      EXPECT_EQ(cal.ac1, 1);

      std::uint16_t words[kCalibrationWords];
      calibration_to_words(kDatasheetCalibration, words);
      words[word] = fill == 0 ? 0x0000 : 0xFFFF;
      EXPECT_EQ(first_invalid_calibration_word(words), static_cast<int>(word));
      EXPECT_FALSE(is_valid(calibration_from_words(words)));
    }
  }
  // Half-bad words are fine: only a whole 0x0000 / 0xFFFF word is a failed read.
  std::uint16_t words[kCalibrationWords];
  calibration_to_words(kDatasheetCalibration, words);
  words[1] = 0x00FF;
  words[2] = 0xFF00;
  EXPECT_EQ(first_invalid_calibration_word(words), -1);
}

TEST(Bmp085Calibration, WordsRoundTrip) {
  std::uint16_t words[kCalibrationWords];
  calibration_to_words(kDatasheetCalibration, words);
  EXPECT_EQ(words[0], 0x0198u);
  EXPECT_EQ(words[2], 0xC7D1u);
  EXPECT_EQ(words[8], 0x8000u);
  EXPECT_EQ(words[10], 0x0B34u);
  expect_equal(calibration_from_words(words), kDatasheetCalibration);
}

}  // namespace
}  // namespace wimu::drivers
