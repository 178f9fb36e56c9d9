// The per-sample computation from raw readings to the telemetry record: datasheet
// compensation, range check, ISA altitude, the method chain and bias capture.
//
// It is the single definition of "what the unit computed": the application runs it on every
// acquired sample and `wimu replay` runs the same code on the raw UT/UP of a capture, which is
// why a replay on the PC is bit-exact with the unit.
#pragma once

#include <cstdint>

#include "drivers/bmp085/bmp085_calibration.hpp"
#include "drivers/bmp085/bmp085_compensation.hpp"
#include "dsp/method_chain.hpp"
#include "firmware/app/sample_record.hpp"
#include "firmware/sample_flags.hpp"

namespace wimu::fw {

struct PipelineConfig {
  std::int32_t p0_pa = 101325;
  dsp::ChainConfig chain{};
};

// The raw half of a sample, as the driver delivered it.
struct RawSample {
  std::uint16_t ut = 0;
  std::uint32_t up = 0;
  std::uint8_t oss = 0;
  std::uint16_t health = 0;  // driver bits (sample_flags 0..9); kNoData-class bits mean no reading
};

// Driver health bits that make a sample suspect: the reading was acquired without a bus error
// but the driver knows it does not follow the air. kStuck: UP has been identical for the
// driver's stuck_after_samples samples (a frozen ADC or a stale result register). A suspect
// sample gets kNoData | kRelativeNotValid, altitude and relative altitude 0, and does not feed
// the moving average, the whitening filter or the bias capture. kLate alone is not suspect (a
// late but finished conversion, read after its SCO or EOC said done), nor is kRetried.
inline constexpr std::uint16_t kSuspectHealth = sample_flags::kStuck;

// The chip's specified operating range (datasheet table 1): a compensated value outside it is
// reported, never used as an altitude.
inline constexpr std::int32_t kMinPressurePa = 30000;
inline constexpr std::int32_t kMaxPressurePa = 110000;
inline constexpr std::int32_t kMinTemperatureDc = -400;
inline constexpr std::int32_t kMaxTemperatureDc = 850;

class SamplePipeline {
 public:
  // False (nothing changed) when p0 or the chain configuration is out of range. Resets the
  // chain and the bias capture.
  bool configure(const PipelineConfig& config);
  // What configure() would accept, without touching any state (and without a second
  // pipeline on the stack: the moving-average window alone is 1 KiB).
  [[nodiscard]] static bool accepts(const PipelineConfig& config);
  [[nodiscard]] const PipelineConfig& config() const { return config_; }
  void set_calibration(const drivers::Bmp085Calibration& calibration);
  // Bias capture starts again (the filters keep running).
  void rezero() { chain_.rezero(); }

  SampleRecord process(std::uint32_t sample_index, const RawSample& raw);
  // The same from an already compensated reading (pressure CSV from other sensors): range
  // check, altitude, chain. UT/UP stay 0.
  SampleRecord process_compensated(std::uint32_t sample_index, std::int32_t temperature_dc,
                                   std::int32_t pressure_pa);

 private:
  void finish(SampleRecord& record);

  PipelineConfig config_{};
  dsp::MethodChain chain_{};
  drivers::Bmp085Calibration calibration_{};
  // B5 depends on UT only; UT changes once a second, so the temperature half is cached.
  drivers::Bmp085Temperature temperature_{};
  drivers::CompensationStatus temperature_status_ = drivers::CompensationStatus::ok;
  std::uint16_t cached_ut_ = 0;
  bool temperature_cached_ = false;
};

}  // namespace wimu::fw
