// Double-precision reference of the method chain (tests and tools only): A none, B moving
// average, C moving average then whitening, each followed by the bias capture.
#pragma once

#include <cstddef>

#include "dsp/reference/bias_capture_reference.hpp"
#include "dsp/reference/moving_average_reference.hpp"
#include "dsp/reference/whitening_reference.hpp"

namespace wimu::dsp::reference {

struct ChainOutput {
  double filtered_m = 0.0;
  double relative_m = 0.0;
  bool relative_valid = false;
};

class MethodChain {
 public:
  // method: 'A', 'B' or 'C'.
  MethodChain(char method, std::size_t ma_length, double b0, double b1, double a1,
              std::size_t bias_samples)
      : method_(method), average_(ma_length), whitening_(b0, b1, a1), bias_(bias_samples) {}
  void rezero() { bias_.restart(); }
  ChainOutput push(double altitude_m) {
    ChainOutput out;
    if (method_ == 'A') {
      out.filtered_m = altitude_m;
    } else if (method_ == 'B') {
      out.filtered_m = average_.push(altitude_m);
    } else {
      out.filtered_m = whitening_.push(average_.push(altitude_m));
    }
    out.relative_m = bias_.push(out.filtered_m);
    out.relative_valid = bias_.valid();
    return out;
  }

 private:
  char method_;
  MovingAverage average_;
  WhiteningFilter whitening_;
  BiasCapture bias_;
};

}  // namespace wimu::dsp::reference
