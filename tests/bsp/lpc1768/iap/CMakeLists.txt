wimu_gtest(test_lpc1768_iap SOURCES test_iap.cpp LIBS wimu_lpc1768_drivers LABELS lpc1768)
# Same RTTI setting as the drivers under test (wimu_target_code), so the test's classes derived
# from theirs link.
target_compile_options(test_lpc1768_iap PRIVATE -fno-rtti)
