#include "firmware/app/sample_pipeline.hpp"

#include "dsp/isa_altitude.hpp"
#include "firmware/sample_flags.hpp"

namespace wimu::fw {

bool SamplePipeline::accepts(const PipelineConfig& config) {
  return config.p0_pa >= dsp::kIsaMinP0Pa && config.p0_pa <= dsp::kIsaMaxP0Pa &&
         dsp::MethodChain::accepts(config.chain);
}

bool SamplePipeline::configure(const PipelineConfig& config) {
  if (!accepts(config)) {
    return false;
  }
  chain_.configure(config.chain);
  config_ = config;
  return true;
}

void SamplePipeline::set_calibration(const drivers::Bmp085Calibration& calibration) {
  calibration_ = calibration;
  temperature_cached_ = false;
}

SampleRecord SamplePipeline::process(std::uint32_t sample_index, const RawSample& raw) {
  SampleRecord record;
  record.sample_index = sample_index;
  record.ut = raw.ut;
  record.up = raw.up;
  record.oss = raw.oss;
  record.method = config_.chain.method;
  record.flags = raw.health;

  if ((raw.health & drivers::bmp085_health::kNoData) != 0) {
    record.flags |= sample_flags::kNoData | sample_flags::kRelativeNotValid;
    return record;
  }

  if (!temperature_cached_ || raw.ut != cached_ut_) {
    temperature_status_ = drivers::compensate_temperature(calibration_, raw.ut, temperature_);
    cached_ut_ = raw.ut;
    temperature_cached_ = true;
  }
  std::int32_t pressure_pa = 0;
  drivers::CompensationStatus status = temperature_status_;
  if (status == drivers::CompensationStatus::ok) {
    status = drivers::compensate_pressure(calibration_, temperature_, raw.up, raw.oss, pressure_pa);
  }
  if (status != drivers::CompensationStatus::ok) {
    record.flags |= sample_flags::kCompensationError | sample_flags::kNoData |
                    sample_flags::kRelativeNotValid;
    return record;
  }
  record.temperature_dc = temperature_.temperature_dc;
  record.pressure_pa = pressure_pa;
  if ((raw.health & kSuspectHealth) != 0) {
    // The driver knows this reading is not the air's (see kSuspectHealth): sent as computed
    // (a replay checks it) but flagged as no data, with no altitude, and kept out of the
    // filters so it cannot pull the relative altitude after the fault ends.
    record.flags |= sample_flags::kNoData | sample_flags::kRelativeNotValid;
    return record;
  }
  finish(record);
  return record;
}

SampleRecord SamplePipeline::process_compensated(std::uint32_t sample_index,
                                                 std::int32_t temperature_dc,
                                                 std::int32_t pressure_pa) {
  SampleRecord record;
  record.sample_index = sample_index;
  record.method = config_.chain.method;
  record.temperature_dc = temperature_dc;
  record.pressure_pa = pressure_pa;
  finish(record);
  return record;
}

void SamplePipeline::finish(SampleRecord& record) {
  const bool in_range = record.pressure_pa >= kMinPressurePa &&
                        record.pressure_pa <= kMaxPressurePa &&
                        record.temperature_dc >= kMinTemperatureDc &&
                        record.temperature_dc <= kMaxTemperatureDc;
  std::int32_t altitude_q16_m = 0;
  if (!in_range ||
      !dsp::isa_altitude_q16_m(record.pressure_pa, config_.p0_pa, altitude_q16_m)) {
    // The compensated values are sent as computed (a replay checks them), flagged; nothing
    // reaches the filters, so one bad reading cannot bend the altitude for M samples.
    record.flags |= sample_flags::kOutOfRange | sample_flags::kNoData |
                    sample_flags::kRelativeNotValid;
    return;
  }
  record.altitude_q16_m = altitude_q16_m;
  const dsp::ChainOutput out = chain_.push(altitude_q16_m);
  record.relative_q16_m = out.relative_q16_m;
  if (!out.relative_valid) {
    record.flags |= sample_flags::kRelativeNotValid;
  }
}

}  // namespace wimu::fw
