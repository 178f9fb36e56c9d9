// The paper's pre-processing (section 2.5, method.md steps 1-2), generalised to other rates:
//   1. split the record at gaps: a step larger than kGapFactor median sample periods;
//   2. detrend each segment by fixed 1-minute windows (subtract each window's mean);
//   3. if the rate is not within 2 % of an integer multiple D of 10 Hz, resample the detrended
//      segment by linear interpolation to 10 D Hz (D = ceil(rate / 10 Hz); below 10 Hz, D = 1,
//      i.e. interpolated to 10 Hz, which correlates the white part: reported as a warning);
//   4. an L-point moving average, L = round(0.08 s x rate) clamped to 1..D (the paper's 4 at
//      50 Hz: an 80 ms average), then every D-th sample: Ts = 0.1 s. L <= D keeps averaged white
//      noise uncorrelated (method.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace wimu::tools::identify {

inline constexpr double kGapFactor = 1.5;

struct TimeSeries {
  std::vector<double> t_s;
  std::vector<double> value_m;
};

struct PreprocessOptions {
  double ts_s = 0.1;          // the fitted series' sample period
  double detrend_s = 60.0;    // piecewise-constant detrend window
  double ma_span_s = 0.08;    // the averaging span (4 samples at 50 Hz)
};

struct Segment {
  TimeSeries detrended;   // at the working rate (after any resampling), detrended
  TimeSeries raw;         // at the working rate, not detrended (for the Allan deviation)
  TimeSeries decimated;   // averaged and decimated: the series the windows are fitted on
};

struct Preprocessed {
  double source_rate_hz = 0.0;   // 1 / median step
  double working_rate_hz = 0.0;  // after resampling (= source when none)
  bool resampled = false;
  int ma_length = 4;
  int decimation = 5;
  std::size_t gaps = 0;
  std::vector<Segment> segments;
  std::vector<std::string> notes;  // what was done, for the report
};

// Throws std::invalid_argument when there are fewer than 2 samples or t_s does not strictly
// increase (the loaders check this first, naming the line).
Preprocessed preprocess(const TimeSeries& input, const PreprocessOptions& options = {});

// Helpers shared with the surrogate check and the MA sweep.
std::vector<double> moving_average(const std::vector<double>& x, int length);  // causal, full windows only
TimeSeries average_and_decimate(const TimeSeries& x, int length, int decimation);
void detrend_piecewise_constant(TimeSeries& series, double window_s);

}  // namespace wimu::tools::identify
