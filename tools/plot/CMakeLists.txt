# wimu_plot: PNG figures through gnuplot (host only).
add_library(wimu_plot STATIC plot.cpp)
target_include_directories(wimu_plot PUBLIC ${WIMU_SOURCE_ROOT})
set_property(GLOBAL APPEND PROPERTY WIMU_TOOL_LIBRARIES wimu_plot)
