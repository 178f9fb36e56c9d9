// Time of the per-window ARMA(1,1) exact-ML fit (aim: < 50 us per 300-sample window), of the
// full window analysis (fit + whiteness + FPE order check), and of a 10-minute recording
// (pre-processing + 20 windows, without the order check). Read from build/release/bench/.
#include <benchmark/benchmark.h>

#include "tests/tools/identify/arma_simulation.hpp"
#include "tools/identify/arma11_fit.hpp"
#include "tools/identify/identification.hpp"
#include "tools/identify/preprocess.hpp"

namespace {

using namespace wimu::tools::identify;

std::vector<std::vector<double>> paper_windows(std::size_t count) {
  auto raw = testing::simulate_static_50hz({0.7, 0.26, 0.47}, count * 1500 + 10, 3);
  auto dec = testing::average4_decimate5(raw);
  std::vector<std::vector<double>> w;
  for (std::size_t i = 0; i < count; ++i) w.emplace_back(dec.begin() + static_cast<std::ptrdiff_t>(i * 300),
                                                         dec.begin() + static_cast<std::ptrdiff_t>((i + 1) * 300));
  return w;
}

void BM_FitArma11Window(benchmark::State& state) {
  auto windows = paper_windows(64);
  std::size_t i = 0;
  for (auto _ : state) {
    Arma11Fit fit = fit_arma11(windows[i++ % windows.size()]);
    benchmark::DoNotOptimize(fit);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_FitArma11Window);

void BM_AnalyseWindowWithOrderCheck(benchmark::State& state) {
  auto windows = paper_windows(16);
  std::size_t i = 0;
  for (auto _ : state) {
    WindowResult w = analyse_window(windows[i++ % windows.size()], 0.1, {50.0, 4}, state.range(0) != 0);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_AnalyseWindowWithOrderCheck)->Arg(0)->Arg(1);

void BM_TenMinuteRecording(benchmark::State& state) {
  auto raw = testing::simulate_static_50hz({0.7, 0.26, 0.47}, 30000, 4);
  TimeSeries s;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    s.t_s.push_back(static_cast<double>(k) * 0.02);
    s.value_m.push_back(raw[k]);
  }
  IdentifyOptions options;
  options.order_check = false;
  for (auto _ : state) {
    IdentifyResult r = identify(preprocess(s), options);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_TenMinuteRecording)->Unit(benchmark::kMillisecond);

}  // namespace
