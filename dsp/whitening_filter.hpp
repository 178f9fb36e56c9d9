// First-order IIR whitening filter (the inverted shaping filter of Sabatini & Genovese,
// discretised by the bilinear transform at 50 Hz):
//   y[n] = b0 x[n] + b1 x[n-1] - a1 y[n-1]
// Coefficients in signed Q2.29 (`*_q29`), a 64-bit accumulator, state kept at full precision so
// no limit cycle exceeds one output LSB. Starts in steady state on its first input (the DC
// response to that input), so a constant input gives a constant output from the first sample.
#pragma once

#include <cstdint>

namespace wimu::dsp {

struct WhiteningCoefficientsQ29 {
  std::int32_t b0_q29 = 0;
  std::int32_t b1_q29 = 0;
  std::int32_t a1_q29 = 0;  // denominator 1 + a1 z^-1; |a1| < 1 for stability
};

// The paper's filter (a = -0.86, b = -0.52 at Ts = 0.1 s, unity gain at 25 Hz, DC gain about
// 0.21), designed at 50 Hz by dsp/whitening_design and quantised; a test checks that these
// constants are what the design produces.
extern const WhiteningCoefficientsQ29 kPaperWhiteningQ29;

// True when the coefficients describe a stable filter the fixed-point code can run without
// overflow (|a1| < 1 with margin, |b0|, |b1| within the Q2.29 range).
[[nodiscard]] bool is_usable(const WhiteningCoefficientsQ29& coefficients);

class WhiteningFilter {
 public:
  // False (nothing changed) when !is_usable(coefficients). Resets the state.
  bool set_coefficients(const WhiteningCoefficientsQ29& coefficients);
  [[nodiscard]] const WhiteningCoefficientsQ29& coefficients() const { return coefficients_; }
  void reset();
  std::int32_t push(std::int32_t sample_q16_m);

 private:
  WhiteningCoefficientsQ29 coefficients_ = kPaperWhiteningQ29;
  // Private state layout is the implementation's choice.
  std::int32_t previous_input_q16_m_ = 0;
  std::int64_t previous_output_wide_ = 0;
  bool primed_ = false;
};

}  // namespace wimu::dsp
