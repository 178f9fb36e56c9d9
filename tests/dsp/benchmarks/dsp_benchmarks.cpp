// Per-sample cost of each dsp stage on the host. Inputs are precomputed realistic altitudes /
// pressures so the benchmark measures the stage, not the generator. Items per second = samples.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "dsp/bias_capture.hpp"
#include "dsp/fixed_point.hpp"
#include "dsp/isa_altitude.hpp"
#include "dsp/method_chain.hpp"
#include "dsp/moving_average.hpp"
#include "dsp/whitening_filter.hpp"

namespace {

using namespace wimu::dsp;

constexpr std::size_t kBlock = 4096;

const std::vector<std::int32_t>& pressures_pa() {
  static const std::vector<std::int32_t> values = [] {
    std::mt19937 rng(1);
    std::uniform_int_distribution<std::int32_t> p(kIsaMinPressurePa, kIsaMaxPressurePa);
    std::vector<std::int32_t> v(kBlock);
    for (auto& x : v) {
      x = p(rng);
    }
    return v;
  }();
  return values;
}

const std::vector<std::int32_t>& altitudes_q16() {
  static const std::vector<std::int32_t> values = [] {
    std::mt19937 rng(2);
    std::normal_distribution<double> noise(0.0, 0.5);
    std::vector<std::int32_t> v(kBlock);
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] = static_cast<std::int32_t>(std::lround((152.3 + noise(rng)) * kQ16One));
    }
    return v;
  }();
  return values;
}

void BM_IsaAltitude(benchmark::State& state) {
  const auto& p = pressures_pa();
  std::size_t i = 0;
  for (auto _ : state) {
    std::int32_t h = 0;
    benchmark::DoNotOptimize(isa_altitude_q16_m(p[i], kStandardSeaLevelPa, h));
    benchmark::DoNotOptimize(h);
    i = (i + 1) % kBlock;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_IsaAltitude);

void BM_MovingAverage(benchmark::State& state) {
  MovingAverage average;
  average.set_length(static_cast<std::uint16_t>(state.range(0)));
  const auto& x = altitudes_q16();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(average.push(x[i]));
    i = (i + 1) % kBlock;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_MovingAverage)->Arg(4)->Arg(5)->Arg(256);

void BM_Whitening(benchmark::State& state) {
  WhiteningFilter filter;
  const auto& x = altitudes_q16();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(filter.push(x[i]));
    i = (i + 1) % kBlock;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Whitening);

void BM_BiasCapture(benchmark::State& state) {
  BiasCapture bias;
  const auto& x = altitudes_q16();
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == 0) {
      bias.restart();  // keep capturing part of the time, as after a re-zero
    }
    benchmark::DoNotOptimize(bias.push(x[i]));
    i = (i + 1) % kBlock;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_BiasCapture);

void BM_MethodChain(benchmark::State& state) {
  MethodChain chain;
  ChainConfig config;
  config.method = static_cast<Method>(state.range(0));
  chain.configure(config);
  const auto& x = altitudes_q16();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(chain.push(x[i]));
    i = (i + 1) % kBlock;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_MethodChain)->Arg(0)->Arg(1)->Arg(2);

void BM_AltitudeAndChainC(benchmark::State& state) {
  MethodChain chain;
  ChainConfig config;
  config.method = Method::c;
  chain.configure(config);
  const auto& p = pressures_pa();
  std::size_t i = 0;
  for (auto _ : state) {
    std::int32_t h = 0;
    isa_altitude_q16_m(p[i], kStandardSeaLevelPa, h);
    benchmark::DoNotOptimize(chain.push(h));
    i = (i + 1) % kBlock;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_AltitudeAndChainC);

}  // namespace
