#include "tools/identify/whiteness.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <stdexcept>

namespace wimu::tools::identify {

std::vector<double> periodogram(const std::vector<double>& series) {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, series);
  std::vector<double> power(series.size() / 2 + 1);
  for (std::size_t j = 0; j < power.size(); ++j) power[j] = std::norm(spectrum[j]);
  return power;
}

WhitenessResult bartlett_whiteness(const std::vector<double>& series) {
  if (series.size() < 8) throw std::invalid_argument("whiteness test needs at least 8 samples");
  const std::vector<double> power = periodogram(series);
  WhitenessResult result;
  result.q = (series.size() - 2) / 2;
  double total = 0.0;
  for (std::size_t j = 1; j <= result.q; ++j) total += power[j];
  const double qd = static_cast<double>(result.q);
  result.bound = 1.36 / std::sqrt(qd);
  if (!(total > 0.0)) {
    result.statistic = 1.0;  // a constant series has no spectrum to be flat
    result.white = false;
    return result;
  }
  double cumulative = 0.0;
  for (std::size_t j = 1; j <= result.q; ++j) {
    cumulative += power[j];
    const double dev = std::fabs(cumulative / total - static_cast<double>(j) / qd);
    if (dev > result.statistic) result.statistic = dev;
  }
  result.white = result.statistic < result.bound;
  return result;
}

}  // namespace wimu::tools::identify
