wimu_gtest(dsp_moving_average_test
  SOURCES moving_average_test.cpp
  LIBS wimu_dsp wimu_dsp_design
  LABELS dsp)
# The 10^8-sample no-drift run: a normal ctest test, labelled `long` (only: wimu_gtest passes one label through gtest_discover_tests) so it can be picked out
# (ctest -L long) or left out (ctest -LE long) when iterating.
wimu_gtest(dsp_moving_average_long_test
  SOURCES moving_average_long_test.cpp
  LIBS wimu_dsp
  LABELS long)
