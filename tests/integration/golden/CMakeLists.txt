# Same seed, same bytes: committed capture digests for a short run of each scenario.
add_test(NAME integration.golden_captures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.sh $<TARGET_FILE:wimu>
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_CURRENT_SOURCE_DIR}/digests.txt)
set_tests_properties(integration.golden_captures PROPERTIES LABELS integration)
