// M-point moving average, M in 1..kMaxMovingAverageLength, on Q16.16 metres. The running sum is
// exact integer arithmetic (add the new sample, subtract the one leaving), so it never drifts
// however long it runs. Starts in steady state: the first sample fills the whole window.
#pragma once

#include <cstdint>

namespace wimu::dsp {

inline constexpr std::uint16_t kMaxMovingAverageLength = 256;

class MovingAverage {
 public:
  // False (nothing changed) when length is 0 or above the maximum. Resets the window.
  bool set_length(std::uint16_t length);
  [[nodiscard]] std::uint16_t length() const { return length_; }
  void reset();
  // Returns the mean of the last M inputs, rounded to nearest (ties away from zero).
  std::int32_t push(std::int32_t sample_q16_m);

 private:
  std::int32_t window_[kMaxMovingAverageLength] = {};
  std::int64_t sum_ = 0;
  std::uint16_t length_ = 4;
  std::uint16_t next_ = 0;
  std::int8_t shift_ = 2;  // log2(length) when the length is a power of two (fast path), else -1
  bool primed_ = false;
};

}  // namespace wimu::dsp
