wimu_gtest(test_lpc1768_can
  SOURCES test_can_bit_timing.cpp test_can_controller.cpp
  LIBS wimu_lpc1768_drivers wimu_can
  LABELS can)
