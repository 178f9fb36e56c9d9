# AddressSanitizer + UndefinedBehaviorSanitizer for the host build (preset `host`).
# UBSan is made fatal so that a test run that merely prints a report still fails.
option(WIMU_SANITIZE "Build the host with ASan and UBSan" OFF)
if(WIMU_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
