#include "dsp/design/whitening_design.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "dsp/design/noise_model_map.hpp"

namespace wimu::dsp::design {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kQ29 = 536870912.0;  // 2^29

void require(bool ok, const std::string& message) {
  if (!ok) {
    throw std::invalid_argument(message);
  }
}

}  // namespace

double whitening_gain(const WhiteningCoefficients& c, double f_hz, double fs_hz) {
  const std::complex<double> z_inv = std::polar(1.0, -2.0 * kPi * f_hz / fs_hz);
  return std::abs((c.b0 + c.b1 * z_inv) / (1.0 + c.a1 * z_inv));
}

bool quantise_q29(const WhiteningCoefficients& c, WhiteningCoefficientsQ29& out,
                  const char** problem) {
  const char* why = nullptr;
  WhiteningCoefficientsQ29 q;
  const double limit = 2147483647.0;
  const double values[3] = {std::round(c.b0 * kQ29), std::round(c.b1 * kQ29),
                            std::round(c.a1 * kQ29)};
  for (double v : values) {
    if (!std::isfinite(v) || v > limit || v < -limit - 1.0) {
      why = "a coefficient is outside the Q2.29 range (|c| < 4)";
    }
  }
  if (why == nullptr) {
    q.b0_q29 = static_cast<std::int32_t>(values[0]);
    q.b1_q29 = static_cast<std::int32_t>(values[1]);
    q.a1_q29 = static_cast<std::int32_t>(values[2]);
    if (!is_usable(q)) {
      why = "the quantised filter is not usable by the firmware (pole radius above 1 - 2^-10 or "
            "impulse-response l1 norm not below 1.99)";
    }
  }
  if (why != nullptr) {
    if (problem != nullptr) {
      *problem = why;
    }
    return false;
  }
  out = q;
  return true;
}

WhiteningCoefficients to_double(const WhiteningCoefficientsQ29& q) {
  return {q.b0_q29 / kQ29, q.b1_q29 / kQ29, q.a1_q29 / kQ29};
}

WhiteningDesign design_whitening(const NoiseModel& model, const WhiteningDesignOptions& options) {
  require(std::isfinite(model.tau_s) && model.tau_s > 0.0, "tau_s must be a positive number");
  require(std::isfinite(model.sigma_c_m) && model.sigma_c_m >= 0.0,
          "sigma_c_m must be a non-negative number");
  require(std::isfinite(model.sigma_u_m) && model.sigma_u_m > 0.0,
          "sigma_u_m must be a positive number");
  require(std::isfinite(model.sigma_u_period_s) && model.sigma_u_period_s > 0.0,
          "the sample period of sigma_u must be positive");
  require(std::isfinite(options.fs_hz) && options.fs_hz > 0.0, "fs must be positive");
  require(std::isfinite(options.unity_gain_hz) && options.unity_gain_hz >= 0.0 &&
              options.unity_gain_hz <= 0.5 * options.fs_hz,
          "the unity-gain frequency must be in [0, fs/2]");

  WhiteningDesign d;
  d.model = model;
  d.options = options;
  d.qc = 2.0 * model.tau_s * model.sigma_c_m * model.sigma_c_m;
  d.qu = model.sigma_u_m * model.sigma_u_m * model.sigma_u_period_s;
  d.k = std::sqrt(d.qu / (d.qc + d.qu));
  // Bilinear transform of (1 + s tau)/(1 + s tau k), s = c (1 - z^-1)/(1 + z^-1), c = 2 fs.
  const double tc = 2.0 * options.fs_hz * model.tau_s;
  const double den = 1.0 + d.k * tc;
  WhiteningCoefficients raw{(1.0 + tc) / den, (1.0 - tc) / den, (1.0 - d.k * tc) / den};
  const double g = whitening_gain(raw, options.unity_gain_hz, options.fs_hz);
  d.coefficients = {raw.b0 / g, raw.b1 / g, raw.a1};
  d.zero_hz = 1.0 / (2.0 * kPi * model.tau_s);
  d.pole_hz = 1.0 / (2.0 * kPi * model.tau_s * d.k);
  d.zero_z = -d.coefficients.b1 / d.coefficients.b0;
  d.pole_z = -d.coefficients.a1;
  d.dc_gain = whitening_gain(d.coefficients, 0.0, options.fs_hz);
  d.nyquist_gain = whitening_gain(d.coefficients, 0.5 * options.fs_hz, options.fs_hz);
  const char* problem = "";
  d.q29_usable = quantise_q29(d.coefficients, d.q29, &problem);
  d.q29_problem = d.q29_usable ? "" : problem;
  if (d.q29_usable) {
    d.q29_as_double = to_double(d.q29);
    d.q29_dc_gain = whitening_gain(d.q29_as_double, 0.0, options.fs_hz);
  }
  return d;
}

NoiseModel paper_noise_model() {
  NoiseModel model;
  const bool ok = map_arma_bilinear(ArmaModel{-0.86, -0.52, 0.28, 0.1}, model);
  require(ok, "the paper's ARMA model does not map");  // cannot happen: a test holds it
  return model;
}

WhiteningDesign paper_whitening_design() {
  return design_whitening(paper_noise_model(), WhiteningDesignOptions{50.0, 25.0});
}

}  // namespace wimu::dsp::design
