// Host replay throughput: a 1-hour capture (180,000 samples) of the simulated unit on the
// stairs, decoded (COBS, CRC, messages) and recomputed through the firmware's sample pipeline
// (driver compensation + ISA altitude + method chain), as `wimu replay --verify` does it.
// Read samples/s from the items_per_second counter of a release build:
//   cmake --preset release && cmake --build --preset release --target bench_replay
//   build/release/bench/bench_replay
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <vector>

#include "hostsim/simulated_unit.hpp"
#include "tools/capture/capture_reader.hpp"
#include "tools/replay/replay_engine.hpp"

namespace {

using namespace wimu;

const std::vector<std::uint8_t>& one_hour_capture() {
  static const std::vector<std::uint8_t> bytes = [] {
    hostsim::SimulatedUnitConfig config;
    config.scenario = hostsim::ScenarioKind::stairs;
    config.seed = 5;
    hostsim::SimulatedUnit unit(config);
    // WIMU_BENCH_SECONDS shortens the capture for the test run's smoke check.
    const char* seconds = std::getenv("WIMU_BENCH_SECONDS");
    const unsigned long long s = seconds != nullptr ? std::strtoull(seconds, nullptr, 10) : 3600;
    unit.run_until(s * 1000000ull);
    return unit.link().bytes();
  }();
  return bytes;
}

void BM_DecodeCapture(benchmark::State& state) {
  const auto& bytes = one_hour_capture();
  std::size_t samples = 0;
  for (auto _ : state) {
    const tools::capture::Capture capture = tools::capture::decode_capture(bytes);
    samples = capture.stats.samples;
    benchmark::DoNotOptimize(capture.messages.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples));
}
BENCHMARK(BM_DecodeCapture)->Unit(benchmark::kMillisecond);

void BM_ReplayVerify(benchmark::State& state) {
  const tools::capture::Capture capture = tools::capture::decode_capture(one_hour_capture());
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto result = tools::replay::replay_capture(capture, {}, /*verify=*/true);
    samples = result.tally.compared();
    if (result.tally.mismatches != 0) state.SkipWithError("replay mismatch");
    benchmark::DoNotOptimize(result.samples.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples));
}
BENCHMARK(BM_ReplayVerify)->Unit(benchmark::kMillisecond);

void BM_DecodeAndReplay(benchmark::State& state) {
  const auto& bytes = one_hour_capture();
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto capture = tools::capture::decode_capture(bytes);
    const auto result = tools::replay::replay_capture(capture, {}, /*verify=*/true);
    samples = result.tally.compared();
    benchmark::DoNotOptimize(result.samples.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples));
}
BENCHMARK(BM_DecodeAndReplay)->Unit(benchmark::kMillisecond);

}  // namespace
