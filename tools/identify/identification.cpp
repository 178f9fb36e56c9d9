#include "tools/identify/identification.hpp"

#include <cmath>
#include <stdexcept>

#include "tools/identify/order_check.hpp"

namespace wimu::tools::identify {
namespace {

MappedModel from_bilinear(const dsp::design::ArmaModel& arma) {
  MappedModel m;
  dsp::design::NoiseModel model;
  if (!dsp::design::map_arma_bilinear(arma, model)) return m;
  m.valid = true;
  m.tau_s = model.tau_s;
  m.sigma_c_m = model.sigma_c_m;
  m.sigma_u_m = model.sigma_u_m;
  m.s_m = std::sqrt(model.sigma_c_m * model.sigma_c_m + model.sigma_u_m * model.sigma_u_m);
  return m;
}

MappedModel from_exact(const dsp::design::ArmaModel& arma, const dsp::design::ExactMapOptions& options) {
  MappedModel m;
  dsp::design::NoiseModel model;
  dsp::design::ExactMapDetail detail;
  if (!dsp::design::map_arma_exact(arma, options, model, &detail)) return m;
  m.valid = true;
  m.tau_s = model.tau_s;
  m.sigma_c_m = model.sigma_c_m;
  m.sigma_u_m = model.sigma_u_m;
  // The variance of the fitted series the model implies: C + W.
  m.s_m = std::sqrt(detail.gm_variance_decimated_m2 + detail.white_variance_decimated_m2);
  return m;
}

}  // namespace

WindowResult analyse_window(const std::vector<double>& y, double ts_s,
                            const dsp::design::ExactMapOptions& front_end, bool order_check) {
  WindowResult w;
  w.fit = fit_arma11(y);
  w.whiteness = bartlett_whiteness(arma11_innovations(y.data(), y.size(), w.fit.mean, w.fit.a, w.fit.b));
  w.identifiable = std::fabs(w.fit.a - w.fit.b) >= 2.0 * w.fit.sd_a_minus_b;
  double ss = 0.0;
  for (double v : y) ss += (v - w.fit.mean) * (v - w.fit.mean);
  w.sample_sd_m = std::sqrt(ss / static_cast<double>(y.size() - 1));
  if (order_check) {
    std::vector<double> x(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) x[i] = y[i] - w.fit.mean;
    OrderCheck check = check_orders(x);
    w.order_checked = true;
    w.arma11_best_fpe = check.arma11_best;
    w.best_order = check.best;
    w.fpe_arma11 = check.fits.front().fpe;
    for (std::size_t i = 1; i < check.fits.size(); ++i) {
      if (!(check.fits[i].fpe >= w.fpe_best_other)) {
        w.fpe_best_other = check.fits[i].fpe;
        w.best_other_order = order_name(check.fits[i].order);
      }
    }
  }
  const dsp::design::ArmaModel arma{w.fit.a, w.fit.b, w.fit.ho, ts_s};
  w.bilinear = from_bilinear(arma);
  w.exact = from_exact(arma, front_end);
  return w;
}

IdentifySummary summarise(const std::vector<WindowResult>& windows) {
  IdentifySummary s;
  s.windows = windows.size();
  std::vector<double> a, b, ho, sd, tb, te, cb, ce, ub, ue, sb, se;
  for (const auto& w : windows) {
    s.white_windows += w.whiteness.white ? 1U : 0U;
    s.fpe_arma11_best += w.arma11_best_fpe ? 1U : 0U;
    s.unidentifiable += w.identifiable ? 0U : 1U;
    s.exact_invalid += w.exact.valid ? 0U : 1U;
    s.bilinear_invalid += w.bilinear.valid ? 0U : 1U;
    a.push_back(w.fit.a);
    b.push_back(w.fit.b);
    ho.push_back(w.fit.ho);
    sd.push_back(w.sample_sd_m);
    tb.push_back(w.bilinear.tau_s);
    te.push_back(w.exact.tau_s);
    cb.push_back(w.bilinear.sigma_c_m);
    ce.push_back(w.exact.sigma_c_m);
    ub.push_back(w.bilinear.sigma_u_m);
    ue.push_back(w.exact.sigma_u_m);
    sb.push_back(w.bilinear.s_m);
    se.push_back(w.exact.s_m);
  }
  s.a = trimmed_summary(a);
  s.b = trimmed_summary(b);
  s.ho = trimmed_summary(ho);
  s.sample_sd = trimmed_summary(sd);
  s.tau_s = {trimmed_summary(tb), trimmed_summary(te)};
  s.sigma_c_m = {trimmed_summary(cb), trimmed_summary(ce)};
  s.sigma_u_m = {trimmed_summary(ub), trimmed_summary(ue)};
  s.s_m = {trimmed_summary(sb), trimmed_summary(se)};
  return s;
}

IdentifyResult identify(const Preprocessed& data, const IdentifyOptions& options) {
  IdentifyResult result;
  const double ts = static_cast<double>(data.decimation) / data.working_rate_hz;
  result.ts_s = ts;
  const dsp::design::ExactMapOptions front_end{data.working_rate_hz, data.ma_length};
  const std::size_t n = options.window_samples;
  std::size_t index = 0;
  for (std::size_t s = 0; s < data.segments.size(); ++s) {
    const TimeSeries& d = data.segments[s].decimated;
    const std::size_t count = d.value_m.size() / n;
    result.dropped_tail_samples += d.value_m.size() - count * n;
    for (std::size_t k = 0; k < count; ++k) {
      std::vector<double> y(d.value_m.begin() + static_cast<std::ptrdiff_t>(k * n),
                            d.value_m.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
      WindowResult w = analyse_window(y, ts, front_end, options.order_check);
      w.index = index++;
      w.segment = s;
      w.start_s = d.t_s[k * n];
      result.windows.push_back(std::move(w));
    }
  }
  if (result.windows.empty()) {
    throw std::invalid_argument("too short for one window of " + std::to_string(n) +
                                " fitted samples (" + std::to_string(static_cast<double>(n) * ts) +
                                " s of gap-free data)");
  }
  result.summary = summarise(result.windows);
  return result;
}

}  // namespace wimu::tools::identify
