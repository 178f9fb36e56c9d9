wimu_gtest(dsp_method_chain_test
  SOURCES method_chain_test.cpp
  LIBS wimu_dsp wimu_dsp_design
  LABELS dsp)
