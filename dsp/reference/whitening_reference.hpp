// Double-precision reference of the whitening filter (tests and tools only):
//   y[n] = b0 x[n] + b1 x[n-1] - a1 y[n-1], started in steady state on the first input
//   (y[-1] = x[0] (b0 + b1) / (1 + a1), x[-1] = x[0]), as dsp/whitening_filter.hpp.
#pragma once

namespace wimu::dsp::reference {

class WhiteningFilter {
 public:
  WhiteningFilter(double b0, double b1, double a1) : b0_(b0), b1_(b1), a1_(a1) {}
  double push(double x) {
    if (!primed_) {
      x1_ = x;
      y1_ = x * (b0_ + b1_) / (1.0 + a1_);
      primed_ = true;
    }
    const double y = b0_ * x + b1_ * x1_ - a1_ * y1_;
    x1_ = x;
    y1_ = y;
    return y;
  }

 private:
  double b0_;
  double b1_;
  double a1_;
  double x1_ = 0.0;
  double y1_ = 0.0;
  bool primed_ = false;
};

}  // namespace wimu::dsp::reference
