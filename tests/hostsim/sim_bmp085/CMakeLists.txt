wimu_gtest(hostsim_sim_bmp085_test
           SOURCES test_inversion.cpp test_sim_bmp085_registers.cpp test_sim_i2c_bus.cpp
           LIBS wimu_hostsim wimu_drivers LABELS hostsim)
