// The per-sample computation shared by the unit and `wimu replay`: what a suspect sample
// (firmware/app/sample_pipeline.hpp, kSuspectHealth) becomes, and that it leaves the filters
// exactly as if it had never arrived.
#include "firmware/app/sample_pipeline.hpp"

#include <gtest/gtest.h>

#include "drivers/bmp085/bmp085_calibration.hpp"
#include "firmware/sample_flags.hpp"

namespace wimu::fw {
namespace {

constexpr std::uint16_t kUt = 27898;  // datasheet example: 15.0 degC with its calibration

SamplePipeline make_pipeline(dsp::Method method) {
  SamplePipeline p;
  PipelineConfig config;
  config.chain.method = method;
  EXPECT_TRUE(p.configure(config));
  p.set_calibration(drivers::kDatasheetCalibration);
  return p;
}

RawSample raw(std::uint32_t up, std::uint16_t health = 0) {
  RawSample r;
  r.ut = kUt;
  r.up = up;
  r.oss = 0;
  r.health = health;
  return r;
}

// UP around the datasheet example, moving so the filters have something to remember.
std::uint32_t up_at(std::uint32_t k) { return 23843u + (k * 7u) % 23u; }

TEST(SamplePipeline, AStuckSampleIsNoDataAndLeavesTheFiltersUntouched) {
  for (const dsp::Method method : {dsp::Method::a, dsp::Method::b, dsp::Method::c}) {
    SamplePipeline with_stuck = make_pipeline(method);
    SamplePipeline without = make_pipeline(method);
    std::uint32_t index = 0;
    for (std::uint32_t k = 0; k < 80; ++k, ++index) {
      const SampleRecord a = with_stuck.process(index, raw(up_at(k)));
      const SampleRecord b = without.process(index, raw(up_at(k)));
      ASSERT_EQ(a.relative_q16_m, b.relative_q16_m);
    }
    // Five stuck samples reach only one pipeline.
    for (std::uint32_t k = 0; k < 5; ++k, ++index) {
      const SampleRecord s =
          with_stuck.process(index, raw(up_at(79), sample_flags::kStuck));
      EXPECT_EQ(s.sample_index, index);
      EXPECT_NE(s.flags & sample_flags::kStuck, 0);
      EXPECT_NE(s.flags & sample_flags::kNoData, 0);
      EXPECT_NE(s.flags & sample_flags::kRelativeNotValid, 0);
      EXPECT_EQ(s.altitude_q16_m, 0);
      EXPECT_EQ(s.relative_q16_m, 0);
      // The compensated reading is sent as computed (a replay checks it), flagged.
      EXPECT_EQ(s.temperature_dc, 150);
      EXPECT_GT(s.pressure_pa, 69000);
    }
    // Afterwards both pipelines agree bit for bit: the stuck samples fed nothing.
    for (std::uint32_t k = 80; k < 120; ++k, ++index) {
      const SampleRecord a = with_stuck.process(index, raw(up_at(k)));
      const SampleRecord b = without.process(index - 5, raw(up_at(k)));
      ASSERT_EQ(a.altitude_q16_m, b.altitude_q16_m) << "method " << static_cast<int>(method);
      ASSERT_EQ(a.relative_q16_m, b.relative_q16_m) << "method " << static_cast<int>(method);
      ASSERT_EQ(a.flags, b.flags);
    }
  }
}

TEST(SamplePipeline, LateAndRetriedAloneAreNotSuspect) {
  SamplePipeline p = make_pipeline(dsp::Method::b);
  const SampleRecord s =
      p.process(0, raw(23843, sample_flags::kLate | sample_flags::kRetried));
  EXPECT_EQ(s.flags & sample_flags::kNoData, 0);
  EXPECT_NE(s.altitude_q16_m, 0);
}

}  // namespace
}  // namespace wimu::fw
