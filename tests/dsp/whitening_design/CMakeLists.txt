wimu_gtest(dsp_whitening_design_test
  SOURCES whitening_design_test.cpp noise_model_map_test.cpp
  LIBS wimu_dsp wimu_dsp_design
  LABELS dsp)
