# Host tools: the `wimu` executable and the host libraries behind it.
find_package(CLI11 REQUIRED)

# Each tools/<area>/ with a CMakeLists.txt is a host library (identification, I/O, plots...).
# Areas append the libraries the executable needs to the WIMU_TOOL_LIBRARIES property.
wimu_add_subdirectories()

# One file per sub-command; each registers itself (tools/cli/command_registry.hpp).
file(GLOB wimu_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(wimu cli/main.cpp cli/command_registry.cpp ${wimu_command_sources})
target_include_directories(wimu PRIVATE ${WIMU_SOURCE_ROOT})
target_compile_definitions(wimu PRIVATE WIMU_VERSION_STRING="${PROJECT_VERSION}")
get_property(wimu_tool_libraries GLOBAL PROPERTY WIMU_TOOL_LIBRARIES)
target_link_libraries(wimu PRIVATE CLI11::CLI11 ${wimu_tool_libraries})
set_target_properties(wimu PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
