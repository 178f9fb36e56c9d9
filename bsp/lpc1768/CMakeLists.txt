# LPC1768 board support.
#   drivers/ : peripheral drivers written against a register-block type; they compile for the
#              host too, where tests/bsp plays the hardware's side of the registers.
#   (this folder) : startup, vector table, linker script, the board's register addresses and
#              interrupt glue; target only.
file(GLOB lpc1768_driver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/drivers/*.cpp)
if(lpc1768_driver_sources)
  add_library(wimu_lpc1768_drivers STATIC ${lpc1768_driver_sources})
else()
  add_library(wimu_lpc1768_drivers INTERFACE)
endif()
wimu_target_code(wimu_lpc1768_drivers)
target_link_libraries(wimu_lpc1768_drivers INTERFACE wimu_bsp_interfaces)

if(CMAKE_CROSSCOMPILING AND WIMU_BOARD STREQUAL "lpc1768")
  file(GLOB lpc1768_board_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(wimu_bsp_lpc1768 STATIC ${lpc1768_board_sources})
  wimu_target_code(wimu_bsp_lpc1768)
  target_link_libraries(wimu_bsp_lpc1768 PUBLIC wimu_lpc1768_drivers wimu_bsp_interfaces)
  set(WIMU_LPC1768_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/lpc1768.ld CACHE INTERNAL "")
endif()

# The emulated board that runs the real image in the tests (host only).
if(WIMU_HOST_BUILD)
  add_subdirectory(emulator)
endif()
