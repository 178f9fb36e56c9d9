# wimu_add_subdirectories(): adds every direct sub-folder of the current source folder that has
# a CMakeLists.txt, in name order. Folders whose parts are owned separately (board drivers,
# test suites, tool areas) grow without editing a shared list.
function(wimu_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()
