#include "tools/identify/preprocess.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wimu::tools::identify {
namespace {

// Exactly the arguments the format names, so cppcheck can check each call; every format here
// takes %f conversions, so each argument (counts included) is passed as a double.
template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, static_cast<double>(args)...);
  return buffer;
}

TimeSeries resample_linear(const TimeSeries& x, double rate_hz) {
  TimeSeries out;
  const double t0 = x.t_s.front();
  const double t1 = x.t_s.back();
  const auto n = static_cast<std::size_t>(std::floor((t1 - t0) * rate_hz + 1e-9)) + 1;
  std::size_t j = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = t0 + static_cast<double>(k) / rate_hz;
    while (j + 1 < x.t_s.size() && x.t_s[j + 1] < t) ++j;
    double v = x.value_m[j];
    if (j + 1 < x.t_s.size()) {
      const double f = (t - x.t_s[j]) / (x.t_s[j + 1] - x.t_s[j]);
      v = x.value_m[j] + std::clamp(f, 0.0, 1.0) * (x.value_m[j + 1] - x.value_m[j]);
    }
    out.t_s.push_back(t);
    out.value_m.push_back(v);
  }
  return out;
}

}  // namespace

std::vector<double> moving_average(const std::vector<double>& x, int length) {
  std::vector<double> out;
  const auto l = static_cast<std::size_t>(length);
  if (length < 1 || x.size() < l) return out;
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sum += x[i];
    if (i >= l) sum -= x[i - l];
    if (i + 1 >= l) out.push_back(sum / static_cast<double>(length));
  }
  return out;
}

TimeSeries average_and_decimate(const TimeSeries& x, int length, int decimation) {
  TimeSeries out;
  const auto l = static_cast<std::size_t>(length);
  const auto d = static_cast<std::size_t>(decimation);
  // Exact sums (no running sum) so long series keep full precision.
  for (std::size_t j = l - 1; j < x.value_m.size(); j += d) {
    double sum = 0.0;
    for (std::size_t i = 0; i < l; ++i) sum += x.value_m[j - i];
    out.t_s.push_back(x.t_s[j]);
    out.value_m.push_back(sum / static_cast<double>(length));
  }
  return out;
}

void detrend_piecewise_constant(TimeSeries& series, double window_s) {
  const std::size_t n = series.t_s.size();
  if (n == 0) return;
  const double t0 = series.t_s.front();
  std::size_t begin = 0;
  while (begin < n) {
    const double block = std::floor((series.t_s[begin] - t0) / window_s + 1e-9);
    std::size_t end = begin;
    double sum = 0.0;
    while (end < n && std::floor((series.t_s[end] - t0) / window_s + 1e-9) == block) sum += series.value_m[end++];
    const double mean = sum / static_cast<double>(end - begin);
    for (std::size_t i = begin; i < end; ++i) series.value_m[i] -= mean;
    begin = end;
  }
}

Preprocessed preprocess(const TimeSeries& input, const PreprocessOptions& options) {
  const std::size_t n = input.t_s.size();
  if (n < 2 || input.value_m.size() != n) throw std::invalid_argument("need at least 2 samples");
  std::vector<double> steps;
  steps.reserve(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    const double dt = input.t_s[i] - input.t_s[i - 1];
    if (!(dt > 0.0)) throw std::invalid_argument("t_s does not increase at sample " + std::to_string(i));
    steps.push_back(dt);
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median_dt = sorted[sorted.size() / 2];

  Preprocessed out;
  out.source_rate_hz = 1.0 / median_dt;
  const double ratio = out.source_rate_hz * options.ts_s;  // source samples per fitted sample
  const double nearest = std::round(ratio);
  if (nearest >= 1.0 && std::fabs(ratio - nearest) <= 0.02 * ratio) {
    out.decimation = static_cast<int>(nearest);
    out.working_rate_hz = out.source_rate_hz;
  } else {
    out.decimation = std::max(1, static_cast<int>(std::ceil(ratio)));
    out.working_rate_hz = static_cast<double>(out.decimation) / options.ts_s;
    out.resampled = true;
  }
  out.ma_length = std::clamp(static_cast<int>(std::lround(options.ma_span_s * out.working_rate_hz)), 1,
                             out.decimation);

  out.notes.push_back(format("input: %.0f samples, median rate %.3f Hz", static_cast<double>(n),
                             out.source_rate_hz));
  // Split at gaps.
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  std::size_t begin = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (steps[i - 1] > kGapFactor * median_dt) {
      ranges.emplace_back(begin, i);
      begin = i;
      ++out.gaps;
    }
  }
  ranges.emplace_back(begin, n);
  out.notes.push_back(format("gaps (steps > %.1f median periods): %.0f, giving %.0f segment(s)", kGapFactor,
                             static_cast<double>(out.gaps), static_cast<double>(ranges.size())));
  if (out.resampled) {
    out.notes.push_back(format("rate %.3f Hz is not a multiple of %.0f Hz: linear interpolation to %.1f Hz",
                               out.source_rate_hz, 1.0 / options.ts_s, out.working_rate_hz));
    if (ratio < 1.0) {
      out.notes.push_back(
          "warning: the source is slower than the fitted rate; interpolation correlates its white noise, so "
          "sigma_u is biased low, tau high, and whiteness may fail");
    }
  }
  out.notes.push_back(format("detrend: mean removed per %.0f s window; %.0f-point moving average", options.detrend_s,
                             out.ma_length) +
                      format(", then every %.0f-th sample: Ts = %.3f s", out.decimation, options.ts_s));

  for (auto [b, e] : ranges) {
    Segment seg;
    seg.raw.t_s.assign(input.t_s.begin() + static_cast<std::ptrdiff_t>(b), input.t_s.begin() + static_cast<std::ptrdiff_t>(e));
    seg.raw.value_m.assign(input.value_m.begin() + static_cast<std::ptrdiff_t>(b),
                           input.value_m.begin() + static_cast<std::ptrdiff_t>(e));
    seg.detrended = seg.raw;
    detrend_piecewise_constant(seg.detrended, options.detrend_s);
    if (out.resampled && seg.raw.t_s.size() >= 2) {
      seg.raw = resample_linear(seg.raw, out.working_rate_hz);
      seg.detrended = resample_linear(seg.detrended, out.working_rate_hz);
    }
    seg.decimated = average_and_decimate(seg.detrended, out.ma_length, out.decimation);
    out.segments.push_back(std::move(seg));
  }
  return out;
}

}  // namespace wimu::tools::identify
