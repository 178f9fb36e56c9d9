# hostsim/: the PC "board" (docs/architecture.md). Host only: the top-level CMakeLists.txt adds
# this folder in the host build alone. One static library from every hostsim/*.cpp, so the
# files of every engineer working here (sim flash, SocketCAN, ...) join it without editing this.
#
# bsp/, dsp/, drivers/ and firmware/ are added before this folder, so their targets are known
# here. The simulated unit (simulated_unit.cpp) runs the application and needs wimu_app; until
# the application library exists it is left out of the library rather than failing the build.
file(GLOB wimu_hostsim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT wimu_hostsim_sources)
if(NOT TARGET wimu_app)
  list(REMOVE_ITEM wimu_hostsim_sources ${CMAKE_CURRENT_SOURCE_DIR}/simulated_unit.cpp)
endif()

add_library(wimu_hostsim STATIC ${wimu_hostsim_sources})
target_include_directories(wimu_hostsim PUBLIC ${WIMU_SOURCE_ROOT})
foreach(dep wimu_bsp_interfaces wimu_bsp_recorded wimu_drivers wimu_dsp wimu_app)
  if(TARGET ${dep})
    target_link_libraries(wimu_hostsim PUBLIC ${dep})
  endif()
endforeach()

set_property(GLOBAL APPEND PROPERTY WIMU_TOOL_LIBRARIES wimu_hostsim)
