wimu_benchmark(bench_replay SOURCES bench_replay.cpp LIBS wimu_replay wimu_hostsim)
set_tests_properties(bench.bench_replay PROPERTIES ENVIRONMENT WIMU_BENCH_SECONDS=30)

wimu_gtest(test_replay_verify
  SOURCES test_replay_verify.cpp
  LIBS wimu_replay wimu_hostsim wimu_link_tools
  LABELS tools replay)
