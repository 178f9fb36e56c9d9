# dsp/: fixed-point altitude, moving average, whitening IIR, bias capture and the method chain.
# Pure, portable, per-sample code for the board (and bit-identical on the PC): no dependencies.
add_library(wimu_dsp STATIC
  isa_altitude.cpp
)
wimu_target_code(wimu_dsp)

if(WIMU_HOST_BUILD)
  # Host-only, double precision: double references of every stage (dsp/reference/, header-only)
  # and the whitening-filter design shared with the tools (dsp/design/).
  add_library(wimu_dsp_design INTERFACE)
  target_include_directories(wimu_dsp_design INTERFACE ${WIMU_SOURCE_ROOT})
  target_link_libraries(wimu_dsp_design INTERFACE wimu_dsp)
  set_property(GLOBAL APPEND PROPERTY WIMU_TOOL_LIBRARIES wimu_dsp wimu_dsp_design)
endif()
