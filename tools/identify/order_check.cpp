#include "tools/identify/order_check.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wimu::tools::identify {
namespace {

constexpr std::size_t kFirstScored = 4;  // the largest order: all models scored on k >= 4

// Stationarity (AR, polynomial 1 - c1 z - c2 z^2) or invertibility (MA, pass -theta) of a
// polynomial of order <= 2, with a margin: the stability triangle. Orders 3 and 4 (AR only)
// are checked through the companion matrix's eigenvalues.
bool stable(const std::vector<double>& c, double margin = 0.999) {
  if (c.empty()) return true;
  if (c.size() == 1) return std::fabs(c[0]) < margin;
  if (c.size() == 2) {
    return c[1] + c[0] < margin && c[1] - c[0] < margin && std::fabs(c[1]) < margin;
  }
  const auto m = static_cast<Eigen::Index>(c.size());
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index i = 0; i < m; ++i) companion(0, i) = c[static_cast<std::size_t>(i)];
  for (Eigen::Index i = 1; i < m; ++i) companion(i, i - 1) = 1.0;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
  for (Eigen::Index i = 0; i < m; ++i) {
    if (std::abs(solver.eigenvalues()(i)) >= margin) return false;
  }
  return true;
}

bool admissible(const std::vector<double>& ar, const std::vector<double>& ma) {
  std::vector<double> neg(ma.size());
  for (std::size_t i = 0; i < ma.size(); ++i) neg[i] = -ma[i];
  return stable(ar) && stable(neg);
}

// Prediction errors and, when `jac` is given, their derivatives (N x (p+q)).
double residuals(const std::vector<double>& y, const std::vector<double>& ar,
                 const std::vector<double>& ma, Eigen::VectorXd& e, Eigen::MatrixXd* jac) {
  const std::size_t n = y.size();
  const std::size_t p = ar.size();
  const std::size_t q = ma.size();
  e.setZero(static_cast<Eigen::Index>(n));
  if (jac) jac->setZero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(p + q));
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    double pred = 0.0;
    for (std::size_t i = 0; i < p; ++i) {
      if (k >= i + 1) pred += ar[i] * y[k - 1 - i];
    }
    for (std::size_t j = 0; j < q; ++j) {
      if (k >= j + 1) pred += ma[j] * e(static_cast<Eigen::Index>(k - 1 - j));
    }
    const auto kk = static_cast<Eigen::Index>(k);
    e(kk) = y[k] - pred;
    if (jac) {
      // de_k/dar_i = -y_{k-1-i} - sum_j ma_j de_{k-1-j}/dar_i ; de_k/dma_j = -e_{k-1-j} - ...
      for (std::size_t c = 0; c < p + q; ++c) {
        double d = 0.0;
        if (c < p) {
          if (k >= c + 1) d = -y[k - 1 - c];
        } else {
          const std::size_t j = c - p;
          if (k >= j + 1) d = -e(static_cast<Eigen::Index>(k - 1 - j));
        }
        for (std::size_t j = 0; j < q; ++j) {
          if (k >= j + 1) d -= ma[j] * (*jac)(static_cast<Eigen::Index>(k - 1 - j), static_cast<Eigen::Index>(c));
        }
        (*jac)(kk, static_cast<Eigen::Index>(c)) = d;
      }
    }
    if (k >= kFirstScored) sum += e(kk) * e(kk);
  }
  return sum;
}

// Least-squares AR(m) coefficients (conditional on the first m samples).
Eigen::VectorXd ar_least_squares(const std::vector<double>& y, std::size_t m, std::size_t first) {
  const std::size_t n = y.size();
  const auto rows = static_cast<Eigen::Index>(n - first);
  Eigen::MatrixXd x(rows, static_cast<Eigen::Index>(m));
  Eigen::VectorXd t(rows);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::size_t k = static_cast<std::size_t>(r) + first;
    t(r) = y[k];
    for (std::size_t c = 0; c < m; ++c) x(r, static_cast<Eigen::Index>(c)) = y[k - 1 - c];
  }
  return x.colPivHouseholderQr().solve(t);
}

}  // namespace

std::string order_name(ArmaOrder order) {
  if (order.q == 0) return "AR(" + std::to_string(order.p) + ")";
  return "ARMA(" + std::to_string(order.p) + "," + std::to_string(order.q) + ")";
}

OrderFit fit_arma_css(const std::vector<double>& y, ArmaOrder order) {
  if (order.p < 0 || order.q < 0 || order.p > 4 || order.q > 4 || order.p + order.q == 0) {
    throw std::invalid_argument("unsupported ARMA order");
  }
  const auto p = static_cast<std::size_t>(order.p);
  const auto q = static_cast<std::size_t>(order.q);
  if (y.size() < 20 + p + q) throw std::invalid_argument("ARMA fit: window too short");
  OrderFit fit;
  fit.order = order;
  fit.ar.assign(p, 0.0);
  fit.ma.assign(q, 0.0);
  const std::size_t scored = y.size() - kFirstScored;

  if (q == 0) {
    Eigen::VectorXd c = ar_least_squares(y, p, kFirstScored);
    for (std::size_t i = 0; i < p; ++i) fit.ar[i] = c(static_cast<Eigen::Index>(i));
    Eigen::VectorXd e;
    fit.v = residuals(y, fit.ar, fit.ma, e, nullptr) / static_cast<double>(scored);
  } else {
    // Hannan-Rissanen start: long AR, then regression on lagged y and lagged innovations.
    const std::size_t m = std::min<std::size_t>(10, y.size() / 10);
    Eigen::VectorXd long_ar = ar_least_squares(y, m, m);
    std::vector<double> ehat(y.size(), 0.0);
    for (std::size_t k = m; k < y.size(); ++k) {
      double pred = 0.0;
      for (std::size_t i = 0; i < m; ++i) pred += long_ar(static_cast<Eigen::Index>(i)) * y[k - 1 - i];
      ehat[k] = y[k] - pred;
    }
    const std::size_t first = m + q;
    const auto rows = static_cast<Eigen::Index>(y.size() - first);
    Eigen::MatrixXd x(rows, static_cast<Eigen::Index>(p + q));
    Eigen::VectorXd t(rows);
    for (Eigen::Index r = 0; r < rows; ++r) {
      const std::size_t k = static_cast<std::size_t>(r) + first;
      t(r) = y[k];
      for (std::size_t i = 0; i < p; ++i) x(r, static_cast<Eigen::Index>(i)) = y[k - 1 - i];
      for (std::size_t j = 0; j < q; ++j) x(r, static_cast<Eigen::Index>(p + j)) = ehat[k - 1 - j];
    }
    Eigen::VectorXd c = x.colPivHouseholderQr().solve(t);
    for (std::size_t i = 0; i < p; ++i) fit.ar[i] = c(static_cast<Eigen::Index>(i));
    for (std::size_t j = 0; j < q; ++j) fit.ma[j] = c(static_cast<Eigen::Index>(p + j));
    if (!admissible(fit.ar, fit.ma)) {
      std::fill(fit.ar.begin(), fit.ar.end(), 0.0);
      std::fill(fit.ma.begin(), fit.ma.end(), 0.0);
    }
    // Levenberg-Marquardt on the conditional prediction errors.
    Eigen::VectorXd e;
    Eigen::MatrixXd jac;
    double f = residuals(y, fit.ar, fit.ma, e, &jac);
    double lambda = -1.0;
    const auto np = static_cast<Eigen::Index>(p + q);
    for (int it = 0; it < 100; ++it) {
      Eigen::MatrixXd js = jac.bottomRows(static_cast<Eigen::Index>(scored));
      Eigen::VectorXd es = e.tail(static_cast<Eigen::Index>(scored));
      Eigen::MatrixXd h = js.transpose() * js;
      Eigen::VectorXd g = js.transpose() * es;
      if (lambda < 0.0) lambda = 1e-3 * h.diagonal().maxCoeff();
      bool accepted = false;
      bool done = false;
      while (!accepted) {
        Eigen::MatrixXd a = h;
        for (Eigen::Index i = 0; i < np; ++i) a(i, i) += lambda * std::max(h(i, i), 1e-12);
        Eigen::VectorXd d = -a.ldlt().solve(g);
        std::vector<double> ar = fit.ar, ma = fit.ma;
        for (std::size_t i = 0; i < p; ++i) ar[i] += d(static_cast<Eigen::Index>(i));
        for (std::size_t j = 0; j < q; ++j) ma[j] += d(static_cast<Eigen::Index>(p + j));
        if (!d.allFinite() || !admissible(ar, ma)) {
          lambda *= 10.0;
          if (lambda > 1e12) break;
          continue;
        }
        Eigen::VectorXd et;
        Eigen::MatrixXd jt;
        const double ft = residuals(y, ar, ma, et, &jt);
        if (ft <= f) {
          done = (f - ft) <= 1e-12 * f && d.cwiseAbs().sum() <= 1e-8;
          fit.ar = ar;
          fit.ma = ma;
          e = et;
          jac = jt;
          f = ft;
          lambda = std::max(lambda / 3.0, 1e-12);
          accepted = true;
        } else {
          lambda *= 4.0;
          if (lambda > 1e12) break;
        }
      }
      if (!accepted || done) break;
    }
    fit.v = f / static_cast<double>(scored);
  }
  const double d = static_cast<double>(p + q);
  const double nd = static_cast<double>(scored);
  fit.fpe = fit.v * (1.0 + d / nd) / (1.0 - d / nd);
  return fit;
}

OrderCheck check_orders(const std::vector<double>& demeaned_window) {
  static const ArmaOrder kOrders[] = {{1, 1}, {2, 1}, {1, 2}, {2, 2}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  OrderCheck check;
  double best = HUGE_VAL;
  for (const ArmaOrder& order : kOrders) {
    check.fits.push_back(fit_arma_css(demeaned_window, order));
    if (check.fits.back().fpe < best) {
      best = check.fits.back().fpe;
      check.best = order_name(order);
    }
  }
  check.arma11_best = check.fits.front().fpe <= best;
  return check;
}

}  // namespace wimu::tools::identify
