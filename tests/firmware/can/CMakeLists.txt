wimu_gtest(test_can
  SOURCES test_can_codec.cpp test_can_assembler.cpp test_can_telemetry.cpp test_can_dbc.cpp
          dbc_reader.cpp
  LIBS wimu_can
  LABELS can)
target_compile_definitions(test_can PRIVATE WIMU_DBC_PATH="${WIMU_SOURCE_ROOT}/docs/wimu.dbc")
