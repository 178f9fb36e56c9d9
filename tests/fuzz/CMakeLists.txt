# libFuzzer targets (preset `fuzz`, clang-14). Each sub-folder adds its targets with
# wimu_fuzzer(); every target also gets a short bounded ctest run (label `fuzz`) that starts
# from its committed seed corpus and writes new inputs to the build tree only.
set(WIMU_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs in the test command")

# `cmake --build --preset fuzz --target wimu_fuzzers` builds every fuzz target (and only
# them: the rest of the tree is not built with clang).
add_custom_target(wimu_fuzzers)

# wimu_fuzzer(<name> SOURCES ... LIBS ... CORPUS <dir>)
function(wimu_fuzzer name)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${WIMU_SOURCE_ROOT})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(wimu_fuzzers ${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}-corpus)
  file(MAKE_DIRECTORY ${work})
  add_test(NAME fuzz.${name}
           COMMAND ${name} -max_total_time=${WIMU_FUZZ_SECONDS} -print_final_stats=1
                   -timeout=5 ${work} ${ARG_CORPUS})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz")
endfunction()

wimu_add_subdirectories()
