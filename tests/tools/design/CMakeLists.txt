# `wimu design` against the whitening filter's theory, computed independently in the script.
add_test(NAME tools.design.cli
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_design_cli.py $<TARGET_FILE:wimu>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli-work)
set_tests_properties(tools.design.cli PROPERTIES LABELS tools)
