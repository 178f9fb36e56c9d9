add_test(NAME bsp.lpc1768_image
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_lpc1768_image.py
                 ${WIMU_LPC1768_BUILD_DIR})
set_tests_properties(bsp.lpc1768_image PROPERTIES LABELS "image")
