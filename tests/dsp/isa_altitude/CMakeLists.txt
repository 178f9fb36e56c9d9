wimu_gtest(dsp_isa_altitude_test
  SOURCES isa_altitude_test.cpp
  LIBS wimu_dsp wimu_dsp_design
  LABELS dsp)
