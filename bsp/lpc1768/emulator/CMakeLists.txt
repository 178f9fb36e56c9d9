# The emulated LPC1768 board (host only): the real firmware image on Unicorn with models of the
# peripherals the board uses and the hostsim BMP085 on I2C2. Library + the `lpc1768-emu` runner;
# tests/integration/lpc1768_emu runs the image through it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(UNICORN REQUIRED IMPORTED_TARGET unicorn)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(wimu_lpc1768_emulator STATIC
  board.cpp elf_image.cpp gpio_ports.cpp i2c2.cpp iap_rom.cpp nested_interrupts.cpp
  pin_connect.cpp system_control.cpp system_tick.cpp timer0.cpp uart1.cpp watchdog_timer.cpp)
target_include_directories(wimu_lpc1768_emulator PUBLIC ${WIMU_SOURCE_ROOT})
target_link_libraries(wimu_lpc1768_emulator PUBLIC PkgConfig::UNICORN wimu_hostsim)

add_executable(lpc1768-emu main.cpp)
target_link_libraries(lpc1768-emu PRIVATE wimu_lpc1768_emulator wimu_capture wimu_link_tools
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
