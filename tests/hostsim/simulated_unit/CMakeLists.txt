wimu_gtest(hostsim_simulated_unit_test SOURCES test_simulated_unit.cpp
           LIBS wimu_hostsim wimu_app wimu_protocol LABELS hostsim)
