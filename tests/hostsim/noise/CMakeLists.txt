wimu_gtest(hostsim_noise_test SOURCES test_noise_model.cpp test_isa_atmosphere.cpp
           LIBS wimu_hostsim LABELS hostsim)
