// The recorded-data bus, driven the way the acquisition drives a BMP085 (temperature first,
// then pressure, per sample), serving the right recorded values through the driver's maths.
#include "bsp/recorded/recorded_bmp085_bus.hpp"

#include <gtest/gtest.h>

#include "../sim_bmp085/bus_helpers.hpp"
#include "drivers/bmp085/bmp085_calibration.hpp"
#include "drivers/bmp085/bmp085_compensation.hpp"

namespace wimu::bsp {
namespace {

using hostsim::test::read_reg;
using hostsim::test::read_regs;
using hostsim::test::write_regs;

// Datasheet calibration as EEPROM words, written out by hand.
constexpr std::uint16_t kWords[11] = {408,   0xFFB8, 0xC7D1, 32741, 32757, 23153,
                                      6190,  4,      0x8000, 0xDDF9, 2868};

std::uint32_t result24(I2cBus& bus) {
  std::uint8_t b[3] = {};
  EXPECT_EQ(read_regs(bus, 0x77, 0xF6, b, 3), I2cStatus::ok);
  return (std::uint32_t{b[0]} << 16) | (std::uint32_t{b[1]} << 8) | b[2];
}

TEST(RecordedBmp085Bus, AnswersChipIdAndCalibration) {
  const RecordedBmp085Sample samples[1] = {{27898, 23843, 0}};
  RecordedBmp085Bus bus(kWords, samples, 1);
  EXPECT_EQ(read_reg(bus, 0x77, 0xD0), 0x55);
  std::uint8_t eeprom[22] = {};
  ASSERT_EQ(read_regs(bus, 0x77, 0xAA, eeprom, 22), I2cStatus::ok);
  std::uint16_t words[11];
  for (int i = 0; i < 11; ++i) words[i] = static_cast<std::uint16_t>(eeprom[2 * i] << 8 | eeprom[2 * i + 1]);
  drivers::Bmp085Calibration cal{};
  cal = drivers::calibration_from_words(words);
  EXPECT_EQ(cal.ac1, 408);
  EXPECT_EQ(cal.ac3, -14383);
  EXPECT_EQ(cal.mb, -32768);
  EXPECT_EQ(cal.mc, -8711);
  EXPECT_EQ(cal.md, 2868);
  EXPECT_EQ(read_reg(bus, 0x76, 0xD0), -1);
  EXPECT_EQ(bus.counters().address_nacks, 1u);
}

TEST(RecordedBmp085Bus, ServesSampleNOnTheNthPressureConversion) {
  // Temperature read every 2 samples: the CSV's ut is the UT in force, so it only changes
  // where a new temperature was read.
  const RecordedBmp085Sample samples[5] = {
      {27898, 23843, 0}, {27898, 23850, 0}, {27950, 23860, 0}, {27950, 23801, 0}, {28000, 23900, 0}};
  RecordedBmp085Bus bus(kWords, samples, 5);
  const std::uint16_t expected_ut[5] = {27898, 27898, 27950, 27950, 28000};
  for (int n = 0; n < 5; ++n) {
    if (n % 2 == 0) {
      ASSERT_EQ(write_regs(bus, 0x77, {0xF4, 0x2E}), I2cStatus::ok);
      EXPECT_EQ(read_reg(bus, 0x77, 0xF4) & 0x20, 0);  // done at once
      EXPECT_EQ(result24(bus) >> 8, expected_ut[n]) << n;
    }
    EXPECT_EQ(bus.samples_served(), static_cast<std::size_t>(n));
    ASSERT_EQ(write_regs(bus, 0x77, {0xF4, 0x34}), I2cStatus::ok);
    EXPECT_EQ(result24(bus) >> 8, samples[n].up) << n;
  }
  EXPECT_TRUE(bus.exhausted());
  // The datasheet example through the driver: sample 0 is 15.0 C, 69964 Pa.
  drivers::Bmp085Reading r;
  ASSERT_EQ(drivers::compensate(drivers::kDatasheetCalibration, 27898, 23843, 0, r),
            drivers::CompensationStatus::ok);
  EXPECT_EQ(r.pressure_pa, 69964);
  // Past the end: the conversion is refused and counted; other registers still answer.
  EXPECT_EQ(write_regs(bus, 0x77, {0xF4, 0x34}), I2cStatus::data_nack);
  EXPECT_EQ(bus.counters().conversions_after_end, 1u);
  EXPECT_EQ(read_reg(bus, 0x77, 0xD0), 0x55);
  EXPECT_EQ(bus.counters().pressure_conversions, 5u);
  EXPECT_EQ(bus.counters().temperature_conversions, 3u);
  bus.rewind();
  EXPECT_EQ(bus.samples_served(), 0u);
  EXPECT_FALSE(bus.exhausted());
}

TEST(RecordedBmp085Bus, LaysOutUpForTheCommandsOssAndCountsMismatches) {
  const RecordedBmp085Sample samples[3] = {{30000, 190744, 3}, {30000, 95372, 2}, {30000, 95373, 2}};
  RecordedBmp085Bus bus(kWords, samples, 3);
  ASSERT_EQ(write_regs(bus, 0x77, {0xF4, 0xF4}), I2cStatus::ok);  // oss 3
  EXPECT_EQ(result24(bus) >> 5, 190744u);
  EXPECT_EQ(result24(bus), 190744u << 5);
  ASSERT_EQ(write_regs(bus, 0x77, {0xF4, 0xB4}), I2cStatus::ok);  // oss 2
  EXPECT_EQ(result24(bus) >> 6, 95372u);
  EXPECT_EQ(bus.counters().oss_mismatches, 0u);
  ASSERT_EQ(write_regs(bus, 0x77, {0xF4, 0x74}), I2cStatus::ok);  // oss 1 for an oss 2 sample
  EXPECT_EQ(result24(bus) >> 7, 95373u);
  EXPECT_EQ(bus.counters().oss_mismatches, 1u);
}

TEST(RecordedBmp085Bus, SoftResetAndOtherWrites) {
  const RecordedBmp085Sample samples[2] = {{27898, 23843, 0}, {27898, 23844, 0}};
  RecordedBmp085Bus bus(kWords, samples, 2);
  write_regs(bus, 0x77, {0xF4, 0x34});
  ASSERT_EQ(write_regs(bus, 0x77, {0xE0, 0xB6}), I2cStatus::ok);
  EXPECT_EQ(result24(bus), 0x800000u);
  EXPECT_EQ(read_reg(bus, 0x77, 0xF4), 0);
  EXPECT_EQ(bus.samples_served(), 1u);  // a reset does not rewind the recording
  write_regs(bus, 0x77, {0xAA, 0x00});
  EXPECT_EQ(read_reg(bus, 0x77, 0xAA), 408 >> 8);
  I2cTransfer bad;
  bad.address7 = 0x77;
  bad.write_length = 1;
  EXPECT_EQ(bus.start(bad), I2cStatus::bus_error);
  RecordedBmp085Bus empty(kWords, nullptr, 7);
  EXPECT_TRUE(empty.exhausted());
  EXPECT_EQ(write_regs(empty, 0x77, {0xF4, 0x34}), I2cStatus::data_nack);
}

}  // namespace
}  // namespace wimu::bsp
