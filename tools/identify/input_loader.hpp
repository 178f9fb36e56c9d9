// Reads a static recording in any of the formats of the file contract and turns it into
// pressure altitude in metres against time (docs/identification.md):
//   capture      : not text (binary frames) -> decoded as `wimu decode` does -> samples CSV
//   samples CSV  : altitude_m as the firmware computed it; samples whose flags carry kNoData
//                  (firmware/sample_flags.hpp) are skipped (they become gaps)
//   raw CSV      : ut, up, oss and the "# bmp085 calibration:" comment -> the driver's integer
//                  compensation -> the firmware's fixed-point ISA altitude (p0 = 101325 Pa)
//   pressure CSV : t_s, pressure_pa (Pa, fractions allowed) -> double ISA altitude, p0 101325 Pa
//   altitude CSV : t_s, altitude_m
// Empty fields are missing samples (skipped, so they become gaps). Errors (no data, NaN,
// unsorted or repeated t_s, missing columns, a bad calibration) name the file and line.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tools/csv/csv_table.hpp"
#include "tools/identify/preprocess.hpp"

namespace wimu::tools::identify {

enum class InputKind { capture, samples_csv, raw_csv, pressure_csv, altitude_csv };

const char* input_kind_name(InputKind kind);

struct LoadedInput {
  InputKind kind = InputKind::altitude_csv;
  TimeSeries series;
  std::size_t skipped_missing = 0;  // empty fields
  std::size_t skipped_flagged = 0;  // samples CSV rows flagged kNoData
  std::size_t compensation_errors = 0;  // raw rows the compensation or ISA code rejected
  std::vector<std::string> notes;
};

// True when the file's first bytes are not text (a capture).
bool looks_binary(const std::string& path);

// Loads a CSV input (throws wimu::tools::Error, naming file and line, on bad input; a
// directory is refused with its path). A capture must be decoded first (load_input does).
LoadedInput load_csv_input(const std::string& path);
LoadedInput load_csv_table(const csv::CsvTable& table);

// Any input: a capture is decoded in memory (tools/capture, the code of `wimu decode`) into
// the samples CSV text and read from there; messages name the capture.
LoadedInput load_input(const std::string& path);

}  // namespace wimu::tools::identify
