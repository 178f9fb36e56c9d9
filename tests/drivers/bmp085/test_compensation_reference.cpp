// The integer compensation against the double-precision model (bmp085_reference_models.cpp)
// over the chip's operating range (-40..+85 C, 300..1100 hPa), for several calibration sets
// and every oss. Bounds: |dT| <= 1 LSB (0.1 C) and |dp| <= kPressureBoundPa.
//
// Why the pressure bound is several Pa: the integer algorithm truncates B5 (X1, X2), B3 (one
// count of B3 is 100000 / B4 ~ 3 Pa at oss 0), X3 and B4 (relative 1/B4 ~ 3e-5, ~3 Pa at
// 1000 hPa); the errors add. Measured worst case over these sweeps (printed, and recorded as
// the test property `max_abs_dp_pa`): 9.16 Pa (datasheet unit, oss 0); 7.8 Pa at oss 1..3;
// 5.8 and 7.1 Pa for the two other units. Bound held: 10 Pa (about 0.85 m at sea level). It is
// a systematic, deterministic offset of the datasheet algorithm itself (the board and the PC
// compute the same bits), not noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "drivers/bmp085/bmp085_compensation.hpp"
#include "tests/drivers/bmp085/bmp085_reference_models.hpp"

namespace wimu::drivers {
namespace {

constexpr double kTemperatureBoundDc = 1.0;
constexpr double kPressureBoundPa = 10.0;

constexpr Bmp085Calibration kCalibrations[] = {kDatasheetCalibration, test::kWmrx00Calibration,
                                               test::kModmUnitCalibration};

// The physical branch: X1 + MD > 0 (every real unit at every real temperature) and the
// chip's temperature range.
bool in_temperature_range(const test::DoubleResult& d, const Bmp085Calibration& cal,
                          std::uint32_t ut) {
  const double x1 = (static_cast<double>(ut) - cal.ac6) * cal.ac5 / 32768.0;
  return x1 + cal.md > 0 && d.temperature_dc >= -400.0 && d.temperature_dc <= 850.0;
}

TEST(Bmp085CompensationReference, TemperatureWithinOneLsbOverEveryUt) {
  for (const Bmp085Calibration& cal : kCalibrations) {
    double max_dt = 0;
    int compared = 0;
    for (std::uint32_t ut = 0; ut <= 0xFFFF; ++ut) {
      const test::DoubleResult d = test::reference_double(cal, ut, 0, 0);
      if (!in_temperature_range(d, cal, ut)) continue;
      Bmp085Temperature t;
      ASSERT_EQ(compensate_temperature(cal, static_cast<std::uint16_t>(ut), t),
                CompensationStatus::ok);
      const double dt = std::fabs(t.temperature_dc - d.temperature_dc);
      max_dt = std::max(max_dt, dt);
      ASSERT_LE(dt, kTemperatureBoundDc) << "ut=" << ut << " ac1=" << cal.ac1;
      ++compared;
    }
    EXPECT_GT(compared, 3000) << "ac1=" << cal.ac1;  // the sweep really covers -40..85 C
    std::printf("cal ac1=%d: %d UT compared, max |dT| = %.3f (0.1 C)\n", cal.ac1, compared,
                max_dt);
  }
}

TEST(Bmp085CompensationReference, PressureWithinBoundOverUpSweepsAtEveryOss) {
  double worst = 0;
  for (const Bmp085Calibration& cal : kCalibrations) {
    // 24 temperatures spread over the range: the UT of each found by the double model.
    std::uint32_t uts[24];
    int n_ut = 0;
    for (int k = 0; k < 24; ++k) {
      const double target_dc = -400.0 + 1250.0 * k / 23.0;
      std::uint32_t best = 0;
      double best_err = 1e30;
      for (std::uint32_t ut = 0; ut <= 0xFFFF; ++ut) {
        const test::DoubleResult d = test::reference_double(cal, ut, 0, 0);
        if (!in_temperature_range(d, cal, ut)) continue;
        const double err = std::fabs(d.temperature_dc - target_dc);
        if (err < best_err) {
          best_err = err;
          best = ut;
        }
      }
      ASSERT_LT(best_err, 5.0);
      uts[n_ut++] = best;
    }
    for (std::uint8_t oss = 0; oss <= 3; ++oss) {
      double max_dp = 0;
      long compared = 0;
      const std::uint32_t up_end = 1u << (16 + oss);
      const std::uint32_t stride = 1u << oss;
      for (int k = 0; k < n_ut; ++k) {
        const std::uint32_t ut = uts[k];
        Bmp085Temperature t;
        ASSERT_EQ(compensate_temperature(cal, static_cast<std::uint16_t>(ut), t),
                  CompensationStatus::ok);
        // Stride 2^oss, offset by k: across the 24 temperatures every residue of UP is used.
        for (std::uint32_t up = static_cast<std::uint32_t>(k) % stride; up < up_end;
             up += stride) {
          const test::DoubleResult d = test::reference_double(cal, ut, up, oss);
          if (d.pressure_pa < 30000.0 || d.pressure_pa > 110000.0) continue;
          std::int32_t p = 0;
          ASSERT_EQ(compensate_pressure(cal, t, up, oss, p), CompensationStatus::ok);
          const double dp = std::fabs(p - d.pressure_pa);
          max_dp = std::max(max_dp, dp);
          ASSERT_LE(dp, kPressureBoundPa)
              << "ut=" << ut << " up=" << up << " oss=" << int{oss} << " ac1=" << cal.ac1;
          ++compared;
        }
      }
      EXPECT_GT(compared, 24L * 25000);
      std::printf("cal ac1=%d oss %d: %ld samples, max |dp| = %.3f Pa\n", cal.ac1, int{oss},
                  compared, max_dp);
      worst = std::max(worst, max_dp);
    }
  }
  RecordProperty("max_abs_dp_pa", std::to_string(worst));
  std::printf("worst |dp| over all sweeps: %.3f Pa (bound %.1f Pa)\n", worst, kPressureBoundPa);
}

}  // namespace
}  // namespace wimu::drivers
