# The candump writer (hostsim) and reader (tools/can) are compiled in directly rather than
# through wimu_hostsim, so these tests do not wait for the whole simulated unit to build.
wimu_gtest(test_can_tools
  SOURCES test_candump_log.cpp test_can_sample_decoder.cpp test_ready_file.cpp
          ${WIMU_SOURCE_ROOT}/hostsim/candump_writer.cpp
          ${WIMU_SOURCE_ROOT}/hostsim/virtual_clock.cpp
  LIBS wimu_can_tools
  LABELS can)
