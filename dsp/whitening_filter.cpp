#include "dsp/whitening_filter.hpp"

namespace wimu::dsp {
namespace {

constexpr std::int32_t kOneQ29 = 1 << 29;
constexpr std::int64_t kFractionMask = (std::int64_t{1} << 29) - 1;

}  // namespace

// design::paper_whitening_design().q29 (dsp/design/whitening_design.cpp); the test
// tests/dsp/whitening_design recomputes them. As doubles: b0 = 0.954754, b1 = -0.926435,
// a1 = -0.881188 (pole at 1.005 Hz, zero at 0.240 Hz, DC gain 0.2384).
const WhiteningCoefficientsQ29 kPaperWhiteningQ29{512579404, -497375777, -473084269};

bool is_usable(const WhiteningCoefficientsQ29& c) {
  const std::int64_t a1 = c.a1_q29;
  const std::int64_t abs_a1 = a1 < 0 ? -a1 : a1;
  if (abs_a1 > kMaxWhiteningPoleQ29) {
    return false;
  }
  // l1 norm of the impulse response h[0] = b0, h[n] = (b1 - a1 b0)(-a1)^(n-1):
  // |b0| + |b1 - a1 b0| / (1 - |a1|) < 1.99 bounds every output by 1.99 max|x|.
  const std::int64_t b0 = c.b0_q29;
  const std::int64_t abs_b0 = b0 < 0 ? -b0 : b0;
  const std::int64_t h1_q58 = static_cast<std::int64_t>(c.b1_q29) * kOneQ29 - a1 * b0;
  const std::int64_t abs_h1_q58 = h1_q58 < 0 ? -h1_q58 : h1_q58;
  const std::int64_t tail_q29 = abs_h1_q58 / (kOneQ29 - abs_a1);
  return abs_b0 + tail_q29 < kMaxWhiteningL1NormQ29;
}

bool WhiteningFilter::set_coefficients(const WhiteningCoefficientsQ29& coefficients) {
  if (!is_usable(coefficients)) {
    return false;
  }
  coefficients_ = coefficients;
  reset();
  return true;
}

void WhiteningFilter::reset() {
  previous_input_q16_m_ = 0;
  previous_output_wide_ = 0;
  primed_ = false;
}

void WhiteningFilter::prime(std::int32_t sample_q16_m) {
  // The steady state of a constant input x: y = x (b0 + b1) / (1 + a1), in Q16.45. Exact to
  // one Q45 unit by long division (num = q d + r): y = q 2^29 + r 2^29 / d, so no product
  // exceeds 2^62. Runs once per reset, so the 64-bit division is affordable.
  const std::int64_t num_q45 =
      (static_cast<std::int64_t>(coefficients_.b0_q29) + coefficients_.b1_q29) * sample_q16_m;
  const std::int64_t den_q29 = static_cast<std::int64_t>(kOneQ29) + coefficients_.a1_q29;
  const std::int64_t q = num_q45 / den_q29;
  const std::int64_t r = num_q45 - q * den_q29;
  previous_output_wide_ = q * (std::int64_t{1} << 29) + (r * (std::int64_t{1} << 29)) / den_q29;
  previous_input_q16_m_ = sample_q16_m;
  primed_ = true;
}

std::int32_t WhiteningFilter::push(std::int32_t sample_q16_m) {
  if (sample_q16_m > kWhiteningInputLimitQ16) {
    sample_q16_m = kWhiteningInputLimitQ16;
    ++saturated_inputs_;
  } else if (sample_q16_m < -kWhiteningInputLimitQ16) {
    sample_q16_m = -kWhiteningInputLimitQ16;
    ++saturated_inputs_;
  }
  if (!primed_) {
    prime(sample_q16_m);
  }
  // y[n-1] in Q16.45 split into Q16.16 (floor) and the 29 bits below it, so that a1 y[n-1] is
  // two 32x32 products: a1 y_hi (Q45) + (a1 y_lo) >> 29 (Q45, floor: < 1 Q45 unit).
  const std::int64_t y1 = previous_output_wide_;
  const auto y1_hi = static_cast<std::int32_t>(y1 >> 29);
  const auto y1_lo = static_cast<std::int32_t>(y1 & kFractionMask);
  const std::int64_t acc_q45 = static_cast<std::int64_t>(coefficients_.b0_q29) * sample_q16_m +
                               static_cast<std::int64_t>(coefficients_.b1_q29) * previous_input_q16_m_ -
                               static_cast<std::int64_t>(coefficients_.a1_q29) * y1_hi -
                               ((static_cast<std::int64_t>(coefficients_.a1_q29) * y1_lo) >> 29);
  previous_output_wide_ = acc_q45;
  previous_input_q16_m_ = sample_q16_m;
  // |acc| <= 1.99 * 2^30 * 2^29 (is_usable and the input limit): the rounded Q16 fits.
  return static_cast<std::int32_t>((acc_q45 + (std::int64_t{1} << 28)) >> 29);
}

}  // namespace wimu::dsp
