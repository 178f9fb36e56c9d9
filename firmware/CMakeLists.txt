# The application (portable, every build) and one main per board.
#   firmware/<part>.cmake        : portable libraries of the application (protocol, settings,
#                                  can, app), each included here in name order
#   firmware/boards/<board>.cmake : the image for the board being cross-built
file(GLOB wimu_firmware_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT wimu_firmware_parts)
foreach(part ${wimu_firmware_parts})
  include(${part})
endforeach()

if(CMAKE_CROSSCOMPILING)
  include(${CMAKE_CURRENT_SOURCE_DIR}/boards/${WIMU_BOARD}.cmake)
endif()
