# The interfaces every board offers (I2C bus, byte stream, clock, non-volatile store, CAN).
add_library(wimu_bsp_interfaces STATIC i2c_bus.cpp)
wimu_target_code(wimu_bsp_interfaces)

# Board folders: their hardware-independent driver logic builds on the host too (for tests);
# startup code and register addresses only for their own board.
add_subdirectory(lpc1768)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mps2-an385/CMakeLists.txt)
  add_subdirectory(mps2-an385)
endif()
