# The recorded static traces (tests/data/static/) through the firmware pipeline, per method.
file(GLOB static_traces CONFIGURE_DEPENDS ${WIMU_SOURCE_ROOT}/tests/data/static/*.raw.csv)
foreach(trace ${static_traces})
  get_filename_component(name ${trace} NAME_WE)
  add_test(NAME integration.static_trace.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_static_trace.py
                   $<TARGET_FILE:wimu> ${trace} ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(integration.static_trace.${name} PROPERTIES LABELS integration)
endforeach()
