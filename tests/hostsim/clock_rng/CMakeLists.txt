wimu_gtest(hostsim_clock_rng_test SOURCES test_virtual_clock.cpp test_deterministic_rng.cpp
           LIBS wimu_hostsim LABELS hostsim)
