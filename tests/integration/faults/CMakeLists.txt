# Fault injection end to end: streaming continues, right flags, no value without data, recovery.
add_test(NAME integration.faults
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_faults.py
                 $<TARGET_FILE:wimu> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(integration.faults PROPERTIES LABELS integration)
