// Double-precision reference of the M-point moving average (tests and tools only): the mean of
// the last M inputs, the first input filling the window (dsp/moving_average.hpp).
#pragma once

#include <cstddef>
#include <vector>

namespace wimu::dsp::reference {

class MovingAverage {
 public:
  explicit MovingAverage(std::size_t length) : window_(length) {}
  double push(double x) {
    if (!primed_) {
      for (double& v : window_) {
        v = x;
      }
      primed_ = true;
    }
    window_[next_] = x;
    next_ = (next_ + 1) % window_.size();
    double sum = 0.0;  // summed afresh every time: nothing to drift
    for (double v : window_) {
      sum += v;
    }
    return sum / static_cast<double>(window_.size());
  }

 private:
  std::vector<double> window_;
  std::size_t next_ = 0;
  bool primed_ = false;
};

}  // namespace wimu::dsp::reference
