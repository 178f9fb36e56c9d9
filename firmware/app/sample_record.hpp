// One sample as the unit computed it: what a telemetry sample frame carries and what a replay
// on the PC recomputes, field for field.
#pragma once

#include <cstdint>

#include "dsp/method_chain.hpp"

namespace wimu::fw {

struct SampleRecord {
  std::uint32_t sample_index = 0;  // ticks since start; t = index / sample rate
  std::uint16_t ut = 0;            // raw temperature in force for this sample
  std::uint32_t up = 0;            // raw pressure (>> (8 - oss))
  std::uint8_t oss = 0;
  dsp::Method method = dsp::Method::b;
  std::int32_t temperature_dc = 0;   // 0.1 degC
  std::int32_t pressure_pa = 0;
  std::int32_t altitude_q16_m = 0;   // ISA pressure altitude
  std::int32_t relative_q16_m = 0;   // method output minus the captured bias
  std::uint16_t flags = 0;           // firmware/sample_flags.hpp
};

}  // namespace wimu::fw
