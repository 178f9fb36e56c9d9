# The emulated Cortex-M3 image (QEMU mps2-an385), wimu-mps2-an385.elf: the real application
# against the recorded-data BMP085 bus over a raw trace linked into the image. See
# bsp/mps2-an385/, docs/m3-profile.md and tests/integration/mps2_qemu. The board library and the
# bring-up image wimu-mps2-smoke.elf come from bsp/mps2-an385.
#
# WIMU_MPS2_TRACE_CSV: the raw CSV (interfaces.md) compiled into the image. Its path is written
# beside the image (wimu-mps2-an385.trace) so that the test and tools/m3-profile replay exactly
# the trace the image carries.
set(WIMU_MPS2_TRACE_CSV
    ${WIMU_SOURCE_ROOT}/tests/integration/mps2_qemu/data/stairs-oss0-seed3-70s.raw.csv
    CACHE FILEPATH "Raw CSV linked into wimu-mps2-an385.elf")

set(wimu_mps2_missing)
foreach(dep wimu_app wimu_bsp_recorded wimu_protocol)
  if(NOT TARGET ${dep})
    list(APPEND wimu_mps2_missing ${dep})
  endif()
endforeach()
# The adapter from bsp/recorded's bus to the linked trace is written once that bus's API exists.
if(NOT EXISTS ${WIMU_MPS2_AN385_DIR}/recorded_trace_bus.hpp)
  list(APPEND wimu_mps2_missing bsp/mps2-an385/recorded_trace_bus.hpp)
endif()
if(NOT EXISTS ${WIMU_MPS2_TRACE_CSV})
  list(APPEND wimu_mps2_missing ${WIMU_MPS2_TRACE_CSV})
endif()

if(wimu_mps2_missing)
  message(STATUS "mps2-an385: wimu-mps2-an385.elf not built, missing: ${wimu_mps2_missing}")
else()
  include(WimuFirmware)
  set(trace_cpp ${CMAKE_BINARY_DIR}/generated/mps2_linked_trace.cpp)
  add_custom_command(OUTPUT ${trace_cpp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated
    COMMAND ${Python3_EXECUTABLE} ${WIMU_MPS2_AN385_DIR}/trace/raw_csv_to_cpp.py
            ${WIMU_MPS2_TRACE_CSV} ${trace_cpp}
    DEPENDS ${WIMU_MPS2_TRACE_CSV} ${WIMU_MPS2_AN385_DIR}/trace/raw_csv_to_cpp.py
    COMMENT "mps2-an385: linking the raw trace ${WIMU_MPS2_TRACE_CSV}"
    VERBATIM)
  add_executable(wimu-mps2-an385 ${CMAKE_CURRENT_LIST_DIR}/../main_mps2_an385.cpp ${trace_cpp})
  set_target_properties(wimu-mps2-an385 PROPERTIES OUTPUT_NAME wimu-mps2-an385.elf SUFFIX "")
  wimu_target_code(wimu-mps2-an385)
  target_link_libraries(wimu-mps2-an385 PRIVATE
    -Wl,--whole-archive wimu_bsp_mps2_an385 -Wl,--no-whole-archive
    wimu_app wimu_protocol wimu_bsp_recorded wimu_mps2_float_reference)
  wimu_firmware_image(wimu-mps2-an385 LINKER_SCRIPT ${WIMU_MPS2_AN385_LINKER_SCRIPT}
                      FLASH_BUDGET 4194304 RAM_BUDGET 4194304)
  file(WRITE ${CMAKE_BINARY_DIR}/wimu-mps2-an385.trace "${WIMU_MPS2_TRACE_CSV}\n")
endif()

# Stage bench wimu-mps2-bench.elf (bsp/mps2-an385/profile/stage_bench_main.cpp): the per-sample
# library path on a synthetic linked trace, for `tools/m3-profile --bench`. Needs only the
# driver, DSP and protocol libraries.
if(TARGET wimu_protocol AND TARGET wimu_drivers AND TARGET wimu_dsp)
  include(WimuFirmware)
  set(bench_csv ${CMAKE_BINARY_DIR}/generated/mps2_bench_trace.raw.csv)
  set(bench_cpp ${CMAKE_BINARY_DIR}/generated/mps2_bench_trace.cpp)
  add_custom_command(OUTPUT ${bench_csv} ${bench_cpp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated
    COMMAND ${Python3_EXECUTABLE} ${WIMU_MPS2_AN385_DIR}/trace/synthetic_raw_csv.py
            ${bench_csv} 3500
    COMMAND ${Python3_EXECUTABLE} ${WIMU_MPS2_AN385_DIR}/trace/raw_csv_to_cpp.py
            ${bench_csv} ${bench_cpp}
    DEPENDS ${WIMU_MPS2_AN385_DIR}/trace/synthetic_raw_csv.py
            ${WIMU_MPS2_AN385_DIR}/trace/raw_csv_to_cpp.py
    COMMENT "mps2-an385: synthetic bench trace"
    VERBATIM)
  add_executable(wimu-mps2-bench ${WIMU_MPS2_AN385_DIR}/profile/stage_bench_main.cpp ${bench_cpp})
  set_target_properties(wimu-mps2-bench PROPERTIES OUTPUT_NAME wimu-mps2-bench.elf SUFFIX "")
  wimu_target_code(wimu-mps2-bench)
  target_link_libraries(wimu-mps2-bench PRIVATE
    -Wl,--whole-archive wimu_bsp_mps2_an385 -Wl,--no-whole-archive
    wimu_protocol wimu_drivers wimu_dsp wimu_mps2_float_reference)
  wimu_firmware_image(wimu-mps2-bench LINKER_SCRIPT ${WIMU_MPS2_AN385_LINKER_SCRIPT}
                      FLASH_BUDGET 4194304 RAM_BUDGET 4194304)
endif()
