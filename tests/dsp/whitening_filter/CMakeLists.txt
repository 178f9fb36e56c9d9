wimu_gtest(dsp_whitening_filter_test
  SOURCES whitening_filter_test.cpp
  LIBS wimu_dsp wimu_dsp_design
  LABELS dsp)
