// Akaike's final prediction error, FPE = V (1 + d/N) / (1 - d/N), of ARMA(1,1) against the
// higher orders the paper defends it against: ARMA(2,1), (1,2), (2,2) and AR(1..4).
// Every candidate is fitted the same way, by conditional least squares (prediction errors with
// zero pre-sample errors, Levenberg-Marquardt, stationary and invertible), and V is the mean
// squared prediction error over the same samples k = 4..N-1 for all, so the FPEs compare.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace wimu::tools::identify {

struct ArmaOrder {
  int p = 0;  // AR order
  int q = 0;  // MA order
};

struct OrderFit {
  ArmaOrder order;
  std::vector<double> ar;  // y[k] = sum ar_i y[k-i] + e[k] + sum ma_j e[k-j]
  std::vector<double> ma;
  double v = 0.0;          // mean squared prediction error
  double fpe = 0.0;
};

// Conditional least-squares fit of ARMA(p, q), p, q in 0..4 (not both 0). `y` demeaned by the
// caller. Throws std::invalid_argument for N < 20 + p + q.
OrderFit fit_arma_css(const std::vector<double>& y, ArmaOrder order);

struct OrderCheck {
  std::vector<OrderFit> fits;  // [0] is ARMA(1,1), then ARMA(2,1), (1,2), (2,2), AR(1..4)
  std::string best;            // e.g. "ARMA(1,1)"
  bool arma11_best = false;    // ARMA(1,1) has the lowest FPE
};

OrderCheck check_orders(const std::vector<double>& demeaned_window);

std::string order_name(ArmaOrder order);

}  // namespace wimu::tools::identify
