// Double-precision reference of the bias capture (tests and tools only): the mean of the first
// N inputs; relative = x - mean once N inputs were seen, not valid before.
#pragma once

#include <cstddef>

namespace wimu::dsp::reference {

class BiasCapture {
 public:
  explicit BiasCapture(std::size_t samples) : samples_(samples) {}
  void restart() {
    sum_ = 0.0;
    count_ = 0;
    valid_ = false;
  }
  // Returns the relative value (0 while !valid()).
  double push(double x) {
    if (!valid_) {
      sum_ += x;
      if (++count_ < samples_) {
        return 0.0;
      }
      bias_ = sum_ / static_cast<double>(samples_);
      valid_ = true;
    }
    return x - bias_;
  }
  bool valid() const { return valid_; }
  double bias() const { return bias_; }

 private:
  std::size_t samples_;
  double sum_ = 0.0;
  std::size_t count_ = 0;
  double bias_ = 0.0;
  bool valid_ = false;
};

}  // namespace wimu::dsp::reference
