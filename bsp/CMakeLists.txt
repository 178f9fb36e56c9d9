# The interfaces every board offers (I2C bus, byte stream, clock, non-volatile store, CAN).
add_library(wimu_bsp_interfaces STATIC i2c_bus.cpp)
wimu_target_code(wimu_bsp_interfaces)

# Board folders (lpc1768/, mps2-an385/) and portable bus implementations (recorded/): their
# hardware-independent logic builds on the host too (for tests); startup code and register
# addresses only for their own board.
wimu_add_subdirectories()
