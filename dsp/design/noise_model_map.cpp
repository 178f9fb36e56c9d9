#include "dsp/design/noise_model_map.hpp"

#include <cmath>

namespace wimu::dsp::design {

bool map_arma_bilinear(const ArmaModel& arma, NoiseModel& out) {
  const double a = arma.a;
  const double b = arma.b;
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(arma.ho) || !(arma.ho > 0.0) ||
      !(arma.ts_s > 0.0) || !(a > -1.0 && a < 1.0)) {
    return false;
  }
  const double radicand = (b - a) * (1.0 - a * b) / ((1.0 + a) * std::pow(1.0 - a, 3));
  if (!(radicand >= 0.0)) {
    return false;
  }
  const double tau_s = 0.5 * arma.ts_s * (1.0 - a) / (1.0 + a);
  if (!(tau_s > 0.0)) {
    return false;
  }
  out.tau_s = tau_s;
  out.sigma_u_m = arma.ho * (1.0 - b) / (1.0 - a);
  out.sigma_c_m = 2.0 * arma.ho * std::sqrt(radicand);
  out.sigma_u_period_s = arma.ts_s;
  return true;
}

bool map_arma_exact(const ArmaModel& arma, const ExactMapOptions& options, NoiseModel& out,
                    ExactMapDetail* detail) {
  const double a = arma.a;
  const double b = arma.b;
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(arma.ho) || !(arma.ho > 0.0) ||
      !(arma.ts_s > 0.0) || !(a > -1.0 && a < 0.0) || !(options.fs_hz > 0.0) ||
      options.ma_length < 1) {
    return false;
  }
  const double ho2 = arma.ho * arma.ho;
  const double white_variance = ho2 * b / a;
  const double gm_variance = ho2 * (a - b) * (1.0 - a * b) / (a * (1.0 - a * a));
  if (!(white_variance >= 0.0) || !(gm_variance > 0.0)) {
    return false;
  }
  const double tau_s = -arma.ts_s / std::log(-a);
  // The MA's gain on the GM tail: cov of two non-overlapping averages of an AR(1) with
  // coefficient phi, relative to C phi^lag.
  const double phi = std::exp(-1.0 / (options.fs_hz * tau_s));
  double forward = 0.0;
  double backward = 0.0;
  for (int j = 0; j < options.ma_length; ++j) {
    forward += std::pow(phi, j);
    backward += std::pow(phi, -j);
  }
  const double m = options.ma_length;
  const double gain_on_gm = forward * backward / (m * m);
  out.tau_s = tau_s;
  out.sigma_c_m = std::sqrt(gm_variance / gain_on_gm);
  out.sigma_u_m = std::sqrt(white_variance);
  out.sigma_u_period_s = arma.ts_s;
  if (detail != nullptr) {
    detail->gm_variance_decimated_m2 = gm_variance;
    detail->white_variance_decimated_m2 = white_variance;
    detail->ma_gain_on_gm = gain_on_gm;
    detail->sigma_u_before_average_m = std::sqrt(white_variance * m);
  }
  return true;
}

}  // namespace wimu::dsp::design
