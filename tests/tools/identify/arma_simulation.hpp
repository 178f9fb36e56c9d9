// Test-side simulators with known truth, independent of the code under test:
// - an altitude-domain static sensor at 50 Hz: first-order Gauss-Markov (tau, sigma_c) plus white
//   noise (sigma_u at 50 Hz), seeded;
// - the paper's front end done by hand (4-point average, every 5th sample);
// - the true ARMA(1,1) of that decimated series, from its autocovariance (not from the tool's
//   maps): lag 0 = sigma_c^2 sum_{i,j} phi^|i-j| / 16 + sigma_u^2 / 4, lag k >= 1 = C Phi^k with
//   C = sigma_c^2 (sum_j phi^j)(sum_i phi^-i) / 16, Phi = phi^5; (1 - Phi B) y is MA(1), whose
//   invertible factor gives b and Ho.
#pragma once

#include <cmath>
#include <random>
#include <vector>

namespace wimu::tools::identify::testing {

struct StaticTruth {
  double tau_s;
  double sigma_c_m;
  double sigma_u50_m;  // white std at 50 Hz before averaging
};

inline std::vector<double> simulate_static_50hz(const StaticTruth& truth, std::size_t n,
                                                unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double phi = std::exp(-0.02 / truth.tau_s);
  const double drive = truth.sigma_c_m * std::sqrt(1.0 - phi * phi);
  double gm = truth.sigma_c_m * normal(rng);  // stationary start
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    gm = phi * gm + drive * normal(rng);
    out[k] = gm + truth.sigma_u50_m * normal(rng);
  }
  return out;
}

inline std::vector<double> average4_decimate5(const std::vector<double>& x) {
  std::vector<double> out;
  for (std::size_t j = 3; j < x.size(); j += 5) out.push_back((x[j] + x[j - 1] + x[j - 2] + x[j - 3]) / 4.0);
  return out;
}

struct TrueArma {
  double a, b, ho;
  double gm_c;     // C: GM variance seen at 10 Hz (tail extrapolation)
  double white_w;  // W: the rest at lag 0
  double var0;     // total variance at 10 Hz
};

inline TrueArma true_arma_of_front_end(const StaticTruth& t) {
  const double phi = std::exp(-0.02 / t.tau_s);
  double lag0 = 0.0, fwd = 0.0, back = 0.0;
  for (int i = 0; i < 4; ++i) {
    fwd += std::pow(phi, i);
    back += std::pow(phi, -i);
    for (int j = 0; j < 4; ++j) lag0 += std::pow(phi, std::abs(i - j));
  }
  const double var_c = t.sigma_c_m * t.sigma_c_m;
  const double g0 = var_c * lag0 / 16.0 + t.sigma_u50_m * t.sigma_u50_m / 4.0;
  const double c = var_c * fwd * back / 16.0;
  const double big_phi = std::pow(phi, 5);
  const double g1 = c * big_phi, g2 = c * big_phi * big_phi;
  // v = (1 - Phi B) y: lag 0 and lag 1 autocovariances.
  const double v0 = g0 * (1 + big_phi * big_phi) - 2 * big_phi * g1;
  const double v1 = g1 * (1 + big_phi * big_phi) - big_phi * g0 - big_phi * g2;
  const double rho = v1 / v0;  // theta / (1 + theta^2)
  const double theta = (1.0 - std::sqrt(1.0 - 4.0 * rho * rho)) / (2.0 * rho);
  TrueArma out;
  out.a = -big_phi;
  out.b = theta;
  out.ho = std::sqrt(v1 / theta);
  out.gm_c = c;
  out.white_w = g0 - c;
  out.var0 = g0;
  return out;
}

// y[k] + a y[k-1] = e[k] + b e[k-1], stationary start (burn-in of 500 samples).
inline std::vector<double> simulate_arma11(double a, double b, double ho, std::size_t n,
                                           unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, ho);
  double y = 0.0, e_prev = 0.0;
  std::vector<double> out;
  for (std::size_t k = 0; k < n + 500; ++k) {
    const double e = normal(rng);
    y = -a * y + e + b * e_prev;
    e_prev = e;
    if (k >= 500) out.push_back(y);
  }
  return out;
}

}  // namespace wimu::tools::identify::testing
