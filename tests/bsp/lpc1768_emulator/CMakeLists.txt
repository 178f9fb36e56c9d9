wimu_gtest(test_lpc1768_emulator
  SOURCES test_emulated_core.cpp
  LIBS wimu_lpc1768_emulator
  LABELS emulator)
