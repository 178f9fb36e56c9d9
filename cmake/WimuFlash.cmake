# wimu_flash_targets(<image target>): programming a real unit.
#   flash                  lpc21isp over the ISP UART (hold ISP low, reset; or -control with
#                          DTR = reset, RTS = ISP on a suitable adapter)
#   flash-openocd          OpenOCD over SWD/JTAG with target/lpc17xx.cfg
#   flash-dry-run, flash-openocd-dry-run : print the exact command instead of running it
# With -DWIMU_FLASH_DRY_RUN=ON, flash and flash-openocd also only print.
set(WIMU_ISP_PORT "/dev/ttyUSB0" CACHE STRING "Serial port of the LPC1768 ISP UART (UART0)")
set(WIMU_ISP_BAUD "115200" CACHE STRING "ISP baud rate for lpc21isp")
set(WIMU_ISP_CRYSTAL_KHZ "12000" CACHE STRING "Crystal frequency in kHz, as lpc21isp wants it")
set(WIMU_ISP_OPTIONS "-control;-verify" CACHE STRING
    "Extra lpc21isp options (;-list): -control drives reset/ISP through DTR/RTS")
set(WIMU_OPENOCD_INTERFACE "interface/cmsis-dap.cfg" CACHE STRING
    "OpenOCD interface config (the mbed / LPC-Link2 CMSIS-DAP probe; e.g. interface/jlink.cfg)")
set(WIMU_OPENOCD_TARGET "target/lpc17xx.cfg" CACHE STRING "OpenOCD target config")
option(WIMU_FLASH_DRY_RUN "flash targets print their command instead of running it" OFF)
find_program(WIMU_LPC21ISP lpc21isp)
find_program(WIMU_OPENOCD openocd)

function(wimu_flash_targets target)
  get_target_property(elf_name ${target} OUTPUT_NAME)
  string(REGEX REPLACE "\\.elf$" "" stem ${elf_name})
  set(elf ${CMAKE_BINARY_DIR}/${elf_name})
  set(hex ${CMAKE_BINARY_DIR}/${stem}.hex)
  set(lpc21isp ${WIMU_LPC21ISP})
  if(NOT lpc21isp)
    set(lpc21isp lpc21isp)
  endif()
  set(openocd ${WIMU_OPENOCD})
  if(NOT openocd)
    set(openocd openocd)
  endif()
  # lpc21isp [options] file port baud crystal_kHz; the .hex already carries the checksum.
  set(isp_command ${lpc21isp} ${WIMU_ISP_OPTIONS} -hex ${hex} ${WIMU_ISP_PORT} ${WIMU_ISP_BAUD}
                  ${WIMU_ISP_CRYSTAL_KHZ})
  set(openocd_command ${openocd} -f ${WIMU_OPENOCD_INTERFACE} -f ${WIMU_OPENOCD_TARGET}
                      -c "program ${elf} verify reset exit")
  string(REPLACE ";" " " isp_text "${isp_command}")
  set(openocd_text "${openocd} -f ${WIMU_OPENOCD_INTERFACE} -f ${WIMU_OPENOCD_TARGET} -c \"program ${elf} verify reset exit\"")

  add_custom_target(flash-dry-run
    COMMAND ${CMAKE_COMMAND} -E echo "${isp_text}" VERBATIM)
  add_custom_target(flash-openocd-dry-run
    COMMAND ${CMAKE_COMMAND} -E echo "${openocd_text}" VERBATIM)
  if(WIMU_FLASH_DRY_RUN)
    add_custom_target(flash DEPENDS ${target} COMMAND ${CMAKE_COMMAND} -E echo "${isp_text}"
                      VERBATIM)
    add_custom_target(flash-openocd DEPENDS ${target}
                      COMMAND ${CMAKE_COMMAND} -E echo "${openocd_text}" VERBATIM)
  else()
    add_custom_target(flash DEPENDS ${target}
      COMMAND ${CMAKE_COMMAND} -E echo "${isp_text}"
      COMMAND ${isp_command}
      USES_TERMINAL VERBATIM)
    add_custom_target(flash-openocd DEPENDS ${target}
      COMMAND ${CMAKE_COMMAND} -E echo "${openocd_text}"
      COMMAND ${openocd_command}
      USES_TERMINAL VERBATIM)
  endif()
endfunction()
