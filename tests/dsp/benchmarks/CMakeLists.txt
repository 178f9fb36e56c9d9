# Per-stage host benchmarks (read from a release build: build/release/bench/dsp_benchmarks).
wimu_benchmark(dsp_benchmarks
  SOURCES dsp_benchmarks.cpp
  LIBS wimu_dsp)
