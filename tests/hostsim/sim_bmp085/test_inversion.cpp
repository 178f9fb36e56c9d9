// Round trip of the raw-value inversion through the driver's compensation over the BMP085's
// whole range (-40..85 C, 300..1100 hPa), every oss, for the datasheet unit and a second
// calibration (a BMP180 whose words are published in many application notes and forums).
#include "hostsim/bmp085_inversion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "drivers/bmp085/bmp085_compensation.hpp"

namespace wimu::hostsim {
namespace {

using drivers::Bmp085Calibration;

constexpr Bmp085Calibration kOtherUnit{7911, -934, -14306, 31567, 25671, 18974,
                                       5498, 46,   -32768, -11075, 2432};

std::int32_t compensated_pa(const Bmp085Calibration& cal, std::uint16_t ut, std::uint32_t up,
                            std::uint8_t oss) {
  drivers::Bmp085Reading r;
  EXPECT_EQ(drivers::compensate(cal, ut, up, oss, r), drivers::CompensationStatus::ok);
  return r.pressure_pa;
}

class InversionRoundTrip : public ::testing::TestWithParam<Bmp085Calibration> {};

TEST_P(InversionRoundTrip, TemperatureWithinOneCountOverMinus40To85C) {
  const Bmp085Calibration cal = GetParam();
  std::uint16_t previous = 0;
  for (double t_c = -40.0; t_c <= 85.0; t_c += 0.037) {
    std::uint16_t ut = 0;
    ASSERT_TRUE(invert_temperature(cal, t_c, ut)) << t_c;
    drivers::Bmp085Temperature t;
    ASSERT_EQ(drivers::compensate_temperature(cal, ut, t), drivers::CompensationStatus::ok);
    // B5 is in 1/160 C; the nearest UT is within half a UT step of the target, and the output
    // (0.1 C, rounded) within one count.
    ASSERT_LE(std::fabs(t.temperature_dc - t_c * 10.0), 1.0) << t_c;
    ASSERT_GE(ut, previous) << "UT must rise with temperature";
    previous = ut;
  }
}

TEST_P(InversionRoundTrip, PressureWithinOneCountOver300To1100hPaAtEveryOss) {
  const Bmp085Calibration cal = GetParam();
  for (const double t_c : {-20.0, 0.0, 15.0, 25.0, 40.0, 70.0}) {
    std::uint16_t ut = 0;
    ASSERT_TRUE(invert_temperature(cal, t_c, ut));
    for (std::uint8_t oss = 0; oss < 4; ++oss) {
      std::uint32_t previous_up = 0;
      double sum_error = 0.0;
      int points = 0;
      for (double p = 30000.0; p <= 110000.0; p += 71.3) {
        std::uint32_t up = 0;
        ASSERT_TRUE(invert_pressure(cal, ut, oss, p, up)) << p << " oss " << int{oss};
        const std::int32_t got = compensated_pa(cal, ut, up, oss);
        // One count: the larger of 1 Pa and the pressure step between neighbouring UPs.
        const double step = (compensated_pa(cal, ut, up + 1, oss) -
                             compensated_pa(cal, ut, up - 1, oss)) / 2.0;
        const double count = std::fmax(1.0, step);
        ASSERT_LE(std::fabs(got - p), count) << p << " oss " << int{oss} << " T " << t_c;
        ASSERT_GT(up, previous_up);
        previous_up = up;
        // No neighbouring UP is nearer the target by more than the output's 1 Pa resolution.
        const double below = std::fabs(compensated_pa(cal, ut, up - 1, oss) - p);
        const double above = std::fabs(compensated_pa(cal, ut, up + 1, oss) - p);
        ASSERT_GE(std::fmin(below, above), std::fabs(got - p) - 1.0) << p << " oss " << int{oss};
        sum_error += std::fabs(got - p);
        ++points;
      }
      // On average the answer is as good as the ideal ADC: an error uniform over the output
      // step (about 3 Pa at oss 0: mean 0.75 Pa; at oss >= 1 the output's own 1 Pa
      // truncation dominates: mean 0.5 Pa), with a margin for the levels the integer maths
      // skips every 256 Pa (the (p >> 8)^2 term).
      const double mean = sum_error / static_cast<double>(points);
      EXPECT_LE(mean, oss == 0 ? 0.9 : 0.65) << "oss " << int{oss} << " T " << t_c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Units, InversionRoundTrip,
                         ::testing::Values(drivers::kDatasheetCalibration, kOtherUnit));

TEST(Inversion, DatasheetExampleInvertsToItsRawValues) {
  // Datasheet: UT 27898 -> 15.0 C; UP 23843 (oss 0) -> 69964 Pa.
  std::uint16_t ut = 0;
  ASSERT_TRUE(invert_temperature(drivers::kDatasheetCalibration, 15.0, ut));
  EXPECT_NEAR(ut, 27898, 8);  // B5 2400 is reached within a few UT of the example
  std::uint32_t up = 0;
  ASSERT_TRUE(invert_pressure(drivers::kDatasheetCalibration, 27898, 0, 69964.0, up));
  EXPECT_EQ(up, 23843u);
}

TEST(Inversion, HigherOssKeepsTheFinerResolution) {
  std::uint16_t ut = 0;
  ASSERT_TRUE(invert_temperature(drivers::kDatasheetCalibration, 20.0, ut));
  // At oss 3 a count is 0.375 Pa: targets 0.4 Pa apart give different UPs, and a whole
  // pascal spans 2..3 UPs... i.e. UP moves by about 2.7 counts per Pa.
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  ASSERT_TRUE(invert_pressure(drivers::kDatasheetCalibration, ut, 3, 100000.1, a));
  ASSERT_TRUE(invert_pressure(drivers::kDatasheetCalibration, ut, 3, 100000.5, b));
  EXPECT_GT(b, a);
  ASSERT_TRUE(invert_pressure(drivers::kDatasheetCalibration, ut, 3, 100010.1, b));
  EXPECT_NEAR(static_cast<double>(b - a), 10.0 / 0.375, 3.0);
}

TEST(Inversion, UnrepresentableTargetsAreRefused) {
  const auto& cal = drivers::kDatasheetCalibration;
  std::uint32_t up = 0;
  std::uint16_t ut = 0;
  EXPECT_FALSE(invert_pressure(cal, 27898, 0, 1.0e6, up));
  EXPECT_FALSE(invert_pressure(cal, 27898, 0, -5.0, up));
  EXPECT_FALSE(invert_pressure(cal, 27898, 4, 100000.0, up));
  EXPECT_FALSE(invert_pressure(cal, 27898, 0, std::nan(""), up));
  EXPECT_FALSE(invert_temperature(cal, 500.0, ut));
  EXPECT_FALSE(invert_temperature(cal, std::nan(""), ut));
}

}  // namespace
}  // namespace wimu::hostsim
