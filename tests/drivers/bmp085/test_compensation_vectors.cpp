// The BMP085 compensation against the datasheet example and vectors derived independently of
// drivers/ (tests/drivers/bmp085/derive_vectors.py: the datasheet algorithm re-written with
// unbounded integers; run it to see every number used here).
#include <gtest/gtest.h>

#include <cstdint>

#include "drivers/bmp085/bmp085_calibration.hpp"
#include "drivers/bmp085/bmp085_compensation.hpp"

namespace wimu::drivers {
namespace {

// The compensation relies on `>>` of a negative value being an arithmetic shift (implementation
// defined in C++17). Checked here at run time on values the compiler cannot fold.
TEST(Bmp085Compensation, RightShiftOfNegativeValuesIsArithmetic) {
  volatile std::int32_t minus_one = -1;
  volatile std::int32_t v32 = -7357 * 69964;
  volatile std::int64_t v64 = -(std::int64_t{1} << 40) - 3;
  EXPECT_EQ(minus_one >> 1, -1);
  EXPECT_EQ(minus_one >> 31, -1);
  EXPECT_EQ(v32 >> 16, -7855);  // floor(-514725148 / 65536) = floor(-7854.08)
  EXPECT_EQ(v64 >> 1, -(std::int64_t{1} << 39) - 2);
  volatile std::int32_t m7 = -7;
  EXPECT_EQ(m7 / 2, -3);  // and division truncates
}

TEST(Bmp085Compensation, DatasheetExample) {
  Bmp085Reading r;
  ASSERT_EQ(compensate(kDatasheetCalibration, 27898, 23843, 0, r), CompensationStatus::ok);
  EXPECT_EQ(r.temperature_dc, 150);
  EXPECT_EQ(r.pressure_pa, 69964);

  Bmp085Temperature t;
  ASSERT_EQ(compensate_temperature(kDatasheetCalibration, 27898, t), CompensationStatus::ok);
  EXPECT_EQ(t.temperature_dc, 150);
  std::int32_t p = 0;
  ASSERT_EQ(compensate_pressure(kDatasheetCalibration, t, 23843, 0, p), CompensationStatus::ok);
  EXPECT_EQ(p, 69964);
}

struct Vector {
  std::uint16_t ut;
  std::uint32_t up;
  std::uint8_t oss;
  std::int32_t temperature_dc;
  std::int32_t pressure_pa;
};

// From derive_vectors.py with the datasheet calibration: cold (-40.0 C, -20.0 C), room, hot
// (60.0 C, 85.0 C), the chip's pressure range ends and every oss, oss 3 included.
constexpr Vector kVectors[] = {
    {27898, 190744, 3, 150, 69963},  {27898, 47687, 1, 150, 69964},
    {27898, 95375, 2, 150, 69965},   {23095, 11866, 0, -400, 30000},
    {23095, 42234, 0, -400, 110001}, {23095, 277296, 3, -400, 90001},
    {24343, 33072, 0, -200, 90000},  {24343, 80598, 1, -200, 109999},
    {24343, 264576, 3, -200, 90000}, {34045, 27795, 0, 600, 90000},
    {34045, 111180, 2, 600, 89999},  {34045, 271024, 3, 600, 110001},
    {37770, 9034, 0, 850, 29998},    {37770, 258440, 3, 850, 109999},
    {37770, 72280, 3, 850, 30001},   {37770, 53006, 1, 850, 89999},
};

TEST(Bmp085Compensation, IndependentVectors) {
  for (const Vector& v : kVectors) {
    Bmp085Reading r;
    ASSERT_EQ(compensate(kDatasheetCalibration, v.ut, v.up, v.oss, r), CompensationStatus::ok)
        << "ut=" << v.ut << " up=" << v.up << " oss=" << int{v.oss};
    EXPECT_EQ(r.temperature_dc, v.temperature_dc) << "ut=" << v.ut;
    EXPECT_EQ(r.pressure_pa, v.pressure_pa) << "ut=" << v.ut << " up=" << v.up
                                            << " oss=" << int{v.oss};
  }
}

TEST(Bmp085Compensation, TemperatureDivisorZeroIsAnError) {
  // derive_vectors.py: with the datasheet calibration X1 + MD == 0 exactly at UT = 20285.
  Bmp085Reading r{1234, 5678};
  EXPECT_EQ(compensate(kDatasheetCalibration, 20285, 23843, 0, r),
            CompensationStatus::temperature_divisor_zero);
  EXPECT_EQ(r.temperature_dc, 1234);  // untouched
  EXPECT_EQ(r.pressure_pa, 5678);
  Bmp085Temperature t;
  EXPECT_EQ(compensate_temperature(kDatasheetCalibration, 20285, t),
            CompensationStatus::temperature_divisor_zero);
  EXPECT_EQ(compensate(kDatasheetCalibration, 20284, 23843, 0, r), CompensationStatus::ok);
  EXPECT_EQ(compensate(kDatasheetCalibration, 20286, 23843, 0, r), CompensationStatus::ok);
}

TEST(Bmp085Compensation, PressureDivisorZeroIsAnError) {
  // AC4 = 1 (a valid word): B4 = (X3 + 32768) >> 15 is 0 whenever -32768 <= X3 < 0, which
  // derive_vectors.py finds at UT = 30000 among 38164 others.
  Bmp085Calibration cal = kDatasheetCalibration;
  cal.ac4 = 1;
  ASSERT_TRUE(is_valid(cal));
  Bmp085Reading r{1234, 5678};
  EXPECT_EQ(compensate(cal, 30000, 0, 0, r), CompensationStatus::pressure_divisor_zero);
  EXPECT_EQ(r.pressure_pa, 5678);
  // ...and at UT = 27898 B4 = 1: p = 244829598076 does not fit 32 bits: an error, not a number.
  EXPECT_EQ(compensate(cal, 27898, 23843, 0, r), CompensationStatus::result_out_of_range);
  EXPECT_EQ(r.pressure_pa, 5678);
}

TEST(Bmp085Compensation, InputsOutOfRangeAreErrors) {
  Bmp085Reading r;
  EXPECT_EQ(compensate(kDatasheetCalibration, 27898, 23843, 4, r),
            CompensationStatus::oss_out_of_range);
  EXPECT_EQ(compensate(kDatasheetCalibration, 27898, 65536, 0, r),
            CompensationStatus::up_out_of_range);
  EXPECT_EQ(compensate(kDatasheetCalibration, 27898, 65535, 0, r), CompensationStatus::ok);
  EXPECT_EQ(compensate(kDatasheetCalibration, 27898, (1u << 19) - 1, 3, r),
            CompensationStatus::ok);
  EXPECT_EQ(compensate(kDatasheetCalibration, 27898, 1u << 19, 3, r),
            CompensationStatus::up_out_of_range);
  // A Bmp085Temperature compensate_temperature() could not have made.
  std::int32_t p = 0;
  EXPECT_EQ(compensate_pressure(kDatasheetCalibration, Bmp085Temperature{INT32_MIN, 0}, 0, 0, p),
            CompensationStatus::result_out_of_range);
  EXPECT_EQ(compensate_pressure(kDatasheetCalibration, Bmp085Temperature{INT32_MAX, 0}, 0, 0, p),
            CompensationStatus::result_out_of_range);
}

TEST(Bmp085Compensation, StatusNames) {
  EXPECT_STREQ(to_string(CompensationStatus::ok), "ok");
  EXPECT_STRNE(to_string(CompensationStatus::temperature_divisor_zero),
               to_string(CompensationStatus::pressure_divisor_zero));
}

}  // namespace
}  // namespace wimu::drivers
