# AddressSanitizer + UndefinedBehaviorSanitizer for the host build (preset `host`).
# UBSan is made fatal so that a test run that merely prints a report still fails.
option(WIMU_SANITIZE "Build the host with ASan and UBSan" OFF)
if(WIMU_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Fuzz build (preset `fuzz`, clang-14): every object gets libFuzzer coverage and ASan + UBSan;
# the fuzz targets in tests/fuzz link the libFuzzer driver.
option(WIMU_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(WIMU_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
