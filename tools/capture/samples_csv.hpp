// The samples CSV of the file contract (interfaces.md) from decoded sample messages:
//
//   # bmp085 calibration: ac1=408 ac2=-72 ac3=-14383 ac4=32741 ac5=32757 ac6=23153 b1=6190 ...
//   seq,t_s,oss,ut,up,temperature_c,pressure_pa,altitude_m,relative_m,method,flags
//
// seq is the sample index (it does not wrap, unlike the 16-bit frame sequence); t_s is the
// sample index over the sample rate of the info frame in force (50 Hz before the first one),
// 6 decimals. temperature_c has 1 decimal (the unit's resolution), altitudes 6 decimals,
// printed from the Q16.16 value by integer arithmetic: 6 decimals are lossless for Q16.16
// (parse_q16_m gives back the exact value). No number is written that is not valid: with
// kNoData the ut, up, temperature, pressure and both altitudes are empty; with
// kRelativeNotValid relative_m is empty.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "firmware/protocol/info_message.hpp"
#include "firmware/protocol/sample_message.hpp"
#include "tools/capture/capture_reader.hpp"

namespace wimu::tools::capture {

[[nodiscard]] const std::vector<std::string>& samples_csv_columns();

// The comment text after "# ": "bmp085 calibration: ac1=... md=...", the signed/unsigned
// interpretation of each word as the datasheet gives it.
[[nodiscard]] std::string calibration_comment(const fw::protocol::InfoMessage& info);

[[nodiscard]] std::string format_q16_m(std::int32_t value_q16_m);      // "-12.345678"
[[nodiscard]] std::string format_temperature_c(std::int32_t temperature_dc);  // "15.0"
[[nodiscard]] std::string format_time_s(std::uint32_t sample_index, std::uint16_t rate_hz);
// The inverse of format_q16_m for its own output: the nearest Q16.16 value. False for text
// that is not a decimal number in range.
bool parse_q16_m(const std::string& text, std::int32_t& value_q16_m);

// The 11 cells of one row, in samples_csv_columns() order.
[[nodiscard]] std::vector<std::string> samples_csv_cells(const fw::protocol::SampleMessage& sample,
                                                         std::uint16_t sample_rate_hz);

// Calls `row` with the cells of each sample of `capture`, in stream order, each timed at the
// sample rate in force (the latest info frame so far; before the first one, the first one;
// 50 Hz without any). Returns whether an info frame gave the rate.
bool for_each_samples_csv_row(const Capture& capture,
                              const std::function<void(const std::vector<std::string>&)>& row);

struct SamplesCsvSummary {
  std::size_t rows = 0;
  bool calibration_written = false;  // false: no info frame with a valid calibration
  bool rate_from_info = false;       // false: no info frame at all, 50 Hz assumed
};

// Writes the whole CSV ("-" is stdout). Throws wimu::tools::Error when it cannot write.
SamplesCsvSummary write_samples_csv(const Capture& capture, const std::string& path);

}  // namespace wimu::tools::capture
