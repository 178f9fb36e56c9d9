// The whole input domain: every UT 0..65535 at every oss, UP at the ends of 0..2^(16+oss)-1 and
// spread over it, for real and extreme valid calibrations (every coefficient at a limit, tiny
// divisors, pseudo-random words). Run under UBSan (preset host, -fno-sanitize-recover), these
// prove the absence of overflow, negative left shifts and division by zero; each result is also
// compared bit for bit with the 128-bit model (bmp085_reference_models.cpp), statuses included.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "drivers/bmp085/bmp085_calibration.hpp"
#include "drivers/bmp085/bmp085_compensation.hpp"
#include "tests/drivers/bmp085/bmp085_reference_models.hpp"

namespace wimu::drivers {
namespace {

// A small LCG, so the pseudo-random calibrations and UP values are the same on every run.
struct Lcg {
  std::uint32_t state;
  std::uint32_t next() {
    state = state * 1664525u + 1013904223u;
    return state;
  }
  // A calibration word that passes validation (never 0x0000 or 0xFFFF).
  std::uint16_t valid_word() {
    for (;;) {
      const auto w = static_cast<std::uint16_t>(next() >> 16);
      if (w != 0x0000u && w != 0xFFFFu) return w;
    }
  }
};

std::vector<Bmp085Calibration> calibrations(int n_random) {
  std::vector<Bmp085Calibration> cals = {kDatasheetCalibration, test::kWmrx00Calibration,
                                         test::kModmUnitCalibration};
  // Every coefficient at one end of its valid range, in combinations that maximise |X1|, |X2|
  // (MD = 1 or -2: divisor smallest; -1 is 0xFFFF, invalid), B6^2 terms, and make B4 and B7 wrap.
  cals.push_back({32767, 32767, 32767, 65534, 65534, 1, 32767, 32767, 32767, 32767, 1});
  cals.push_back({-32768, -32768, -32768, 1, 65534, 65534, -32768, -32768, -32768, -32768, -2});
  cals.push_back({-32768, 32767, -32768, 65534, 65534, 32768, 32767, -32768, 1, -32768, 1});
  cals.push_back({32767, -32768, 32767, 1, 1, 65534, -32768, 32767, -2, 32767, -2});
  cals.push_back({1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1});
  cals.push_back({-2, -2, -2, 65534, 65534, 65534, -2, -2, -2, -2, -2});
  Lcg rng{12345u};
  for (int i = 0; i < n_random; ++i) {
    std::uint16_t words[kCalibrationWords];
    for (auto& w : words) w = rng.valid_word();
    cals.push_back(calibration_from_words(words));
  }
  for (const auto& cal : cals) EXPECT_TRUE(is_valid(cal));
  return cals;
}

CompensationStatus expected_status(const test::ExactResult& e) {
  switch (e.status) {
    case test::ExactStatus::temperature_divisor_zero:
      return CompensationStatus::temperature_divisor_zero;
    case test::ExactStatus::pressure_divisor_zero:
      return CompensationStatus::pressure_divisor_zero;
    case test::ExactStatus::ok: break;
  }
  const bool fits = e.pressure_pa >= INT32_MIN && e.pressure_pa <= INT32_MAX;
  return fits ? CompensationStatus::ok : CompensationStatus::result_out_of_range;
}

struct Counts {
  long ok = 0, t_zero = 0, p_zero = 0, too_big = 0;
};

void check_one(const Bmp085Calibration& cal, std::uint16_t ut, std::uint32_t up,
               std::uint8_t oss, Counts& counts) {
  const test::ExactResult e = test::reference_exact(cal, ut, up, oss);
  const CompensationStatus want = expected_status(e);
  Bmp085Reading r{-999999, -999999};
  const CompensationStatus got = compensate(cal, ut, up, oss, r);
  ASSERT_EQ(got, want) << "ut=" << ut << " up=" << up << " oss=" << int{oss}
                       << " ac1=" << cal.ac1 << " ac4=" << cal.ac4 << " md=" << cal.md;
  switch (got) {
    case CompensationStatus::ok:
      ++counts.ok;
      ASSERT_EQ(r.temperature_dc, static_cast<std::int64_t>(e.temperature_dc));
      ASSERT_EQ(r.pressure_pa, static_cast<std::int64_t>(e.pressure_pa))
          << "ut=" << ut << " up=" << up << " oss=" << int{oss} << " ac1=" << cal.ac1;
      break;
    case CompensationStatus::temperature_divisor_zero: ++counts.t_zero; break;
    case CompensationStatus::pressure_divisor_zero: ++counts.p_zero; break;
    default: ++counts.too_big; break;
  }
  if (got != CompensationStatus::ok) {
    ASSERT_EQ(r.temperature_dc, -999999);  // an error never leaves a number behind
    ASSERT_EQ(r.pressure_pa, -999999);
  }
}

// Every UT, at every oss, with the two ends of UP and 6 spread values that change with UT.
TEST(Bmp085CompensationDomain, EveryUtAtEveryOssWithUpEndsAndSpread) {
  Counts counts;
  Lcg rng{777u};
  for (const Bmp085Calibration& cal : calibrations(8)) {
    for (std::uint32_t ut = 0; ut <= 0xFFFF; ++ut) {
      for (std::uint8_t oss = 0; oss <= 3; ++oss) {
        const std::uint32_t up_max = (1u << (16 + oss)) - 1;
        const std::uint32_t ups[] = {0, up_max, rng.next() & up_max, rng.next() & up_max};
        for (std::uint32_t up : ups) {
          check_one(cal, static_cast<std::uint16_t>(ut), up, oss, counts);
          if (HasFatalFailure()) return;
        }
      }
    }
  }
  // The sweep reaches every outcome, so the error paths are exercised, not just present.
  EXPECT_GT(counts.ok, 0);
  EXPECT_GT(counts.t_zero, 0);
  EXPECT_GT(counts.p_zero, 0);
  EXPECT_GT(counts.too_big, 0);
  std::printf("ok %ld, X1+MD==0 %ld, B4==0 %ld, too big %ld\n", counts.ok, counts.t_zero,
              counts.p_zero, counts.too_big);
}

// Every UP at every oss (all 2^16..2^19 of them) for a cold, a room and a hot UT and the UT
// ends, on the real units and the extreme sets.
TEST(Bmp085CompensationDomain, EveryUpAtEveryOss) {
  Counts counts;
  const std::vector<Bmp085Calibration> cals = calibrations(0);
  for (const Bmp085Calibration& cal : cals) {
    for (std::uint16_t ut : {std::uint16_t{0}, std::uint16_t{23095}, std::uint16_t{27898},
                             std::uint16_t{37770}, std::uint16_t{0xFFFF}}) {
      for (std::uint8_t oss = 0; oss <= 3; ++oss) {
        const std::uint32_t up_end = 1u << (16 + oss);
        for (std::uint32_t up = 0; up < up_end; ++up) {
          check_one(cal, ut, up, oss, counts);
          if (HasFatalFailure()) return;
        }
      }
    }
  }
  EXPECT_GT(counts.ok, 0);
}

}  // namespace
}  // namespace wimu::drivers
