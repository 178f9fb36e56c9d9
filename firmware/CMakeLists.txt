# The application (portable, every build) and one main per board (firmware/boards/<board>.cmake
# adds the image for the board being built).
file(GLOB wimu_board_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/boards/*.cmake)
if(CMAKE_CROSSCOMPILING)
  include(${CMAKE_CURRENT_SOURCE_DIR}/boards/${WIMU_BOARD}.cmake)
endif()
