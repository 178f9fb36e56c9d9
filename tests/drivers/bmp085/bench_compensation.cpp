// Google Benchmark of the BMP085 compensation (read from build/release/bench/, preset
// release). The per-sample path is compensate_pressure() (temperature once a second);
// compensate() is both halves, what replay does per sample.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "drivers/bmp085/bmp085_calibration.hpp"
#include "drivers/bmp085/bmp085_compensation.hpp"

namespace {

using wimu::drivers::Bmp085Reading;
using wimu::drivers::Bmp085Temperature;
using wimu::drivers::kDatasheetCalibration;

void BM_CompensatePressure(benchmark::State& state) {
  const auto oss = static_cast<std::uint8_t>(state.range(0));
  Bmp085Temperature t;
  (void)wimu::drivers::compensate_temperature(kDatasheetCalibration, 27898, t);
  std::uint32_t up = 20000u << oss;
  for (auto _ : state) {
    std::int32_t p = 0;
    benchmark::DoNotOptimize(
        wimu::drivers::compensate_pressure(kDatasheetCalibration, t, up, oss, p));
    benchmark::DoNotOptimize(p);
    up = up < (40000u << oss) ? up + 1 : 20000u << oss;  // vary the input a little
  }
}
BENCHMARK(BM_CompensatePressure)->DenseRange(0, 3);

void BM_CompensateBoth(benchmark::State& state) {
  std::uint16_t ut = 26000;
  for (auto _ : state) {
    Bmp085Reading r;
    benchmark::DoNotOptimize(wimu::drivers::compensate(kDatasheetCalibration, ut, 23843, 0, r));
    benchmark::DoNotOptimize(r);
    ut = ut < 30000 ? static_cast<std::uint16_t>(ut + 1) : 26000;
  }
}
BENCHMARK(BM_CompensateBoth);

}  // namespace
