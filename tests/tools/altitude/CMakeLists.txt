# `wimu altitude`: output format, values against an independent double ISA formula, bad input.
add_test(NAME tools.altitude
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_altitude.py $<TARGET_FILE:wimu>)
set_tests_properties(tools.altitude PROPERTIES LABELS "tools")
