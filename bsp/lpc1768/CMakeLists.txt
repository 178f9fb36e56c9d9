# LPC1768 board support: startup, vector table, linker script and the peripheral drivers.
add_library(wimu_bsp_lpc1768 STATIC startup.cpp)
wimu_target_code(wimu_bsp_lpc1768)
target_link_libraries(wimu_bsp_lpc1768 PUBLIC wimu_bsp_interfaces)
set(WIMU_LPC1768_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/lpc1768.ld CACHE INTERNAL "")
