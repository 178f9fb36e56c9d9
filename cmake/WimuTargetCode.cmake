# Code that runs on the board is compiled the same way on the host: no exceptions, no RTTI, no
# thread-safe statics (there are no threads on the board). Compiling it like this on the PC too
# proves the tested objects are the freestanding-friendly ones.
function(wimu_target_code target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${WIMU_SOURCE_ROOT})
    return()
  endif()
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)
  target_include_directories(${target} PUBLIC ${WIMU_SOURCE_ROOT})
endfunction()
