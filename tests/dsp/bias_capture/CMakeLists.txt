wimu_gtest(dsp_bias_capture_test
  SOURCES bias_capture_test.cpp
  LIBS wimu_dsp wimu_dsp_design
  LABELS dsp)
