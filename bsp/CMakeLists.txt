# The interfaces every board offers (I2C bus, byte stream, clock, non-volatile store, CAN).
add_library(wimu_bsp_interfaces STATIC i2c_bus.cpp)
wimu_target_code(wimu_bsp_interfaces)

if(CMAKE_CROSSCOMPILING AND WIMU_BOARD STREQUAL "lpc1768")
  add_subdirectory(lpc1768)
endif()
