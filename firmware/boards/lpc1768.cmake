# The LPC1768 image: wimu-lpc1768.elf (+ .bin with the vector checksum, .hex, .map).
include(WimuFirmware)
add_executable(wimu-lpc1768 ${CMAKE_CURRENT_LIST_DIR}/../main_lpc1768.cpp)
set_target_properties(wimu-lpc1768 PROPERTIES OUTPUT_NAME wimu-lpc1768.elf SUFFIX "")
wimu_target_code(wimu-lpc1768)
# The startup objects are only referenced through the vector table, so the whole archive is
# linked; --gc-sections still drops what nothing reaches.
target_link_libraries(wimu-lpc1768 PRIVATE -Wl,--whole-archive wimu_bsp_lpc1768
                      -Wl,--no-whole-archive)
wimu_firmware_image(wimu-lpc1768 LINKER_SCRIPT ${WIMU_LPC1768_LINKER_SCRIPT} LPC17XX
                    FLASH_BUDGET 32768 RAM_BUDGET 8192)
