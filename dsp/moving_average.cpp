#include "dsp/moving_average.hpp"

#include "dsp/rounding_divide.hpp"

namespace wimu::dsp {

bool MovingAverage::set_length(std::uint16_t length) {
  if (length == 0 || length > kMaxMovingAverageLength) {
    return false;
  }
  length_ = length;
  shift_ = -1;
  for (std::int8_t k = 0; k <= 8; ++k) {
    if (static_cast<unsigned>(length) == (1u << static_cast<unsigned>(k))) {
      shift_ = k;
    }
  }
  reset();
  return true;
}

void MovingAverage::reset() {
  sum_ = 0;
  next_ = 0;
  primed_ = false;
}

std::int32_t MovingAverage::push(std::int32_t sample_q16_m) {
  if (!primed_) {
    // Steady state from the first sample: the window holds M copies of it.
    for (std::uint16_t i = 0; i < length_; ++i) {
      window_[i] = sample_q16_m;
    }
    sum_ = static_cast<std::int64_t>(sample_q16_m) * length_;
    next_ = 0;
    primed_ = true;
  }
  // Exact: every sample added is subtracted again M samples later, so the sum is always the
  // sum of the window (|sum| <= 256 * 2^31 = 2^39), however long the filter runs.
  sum_ += static_cast<std::int64_t>(sample_q16_m) - window_[next_];
  window_[next_] = sample_q16_m;
  next_ = static_cast<std::uint16_t>(next_ + 1u == length_ ? 0u : next_ + 1u);
  if (shift_ >= 0) {
    // Dyadic M (the paper's): round half away from zero by an arithmetic shift, floor((s + o)/M)
    // with o = M/2 for s >= 0 and o = M - 1 - M/2 for s < 0 (= ceil((s - M/2)/M)).
    const std::int64_t half = length_ >> 1;
    const std::int64_t offset = sum_ < 0 ? length_ - 1 - half : half;
    return static_cast<std::int32_t>((sum_ + offset) >> shift_);
  }
  return rounded_divide(sum_, length_);
}

}  // namespace wimu::dsp
