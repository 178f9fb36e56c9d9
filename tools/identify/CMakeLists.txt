# wimu_identify: the paper's ARMA(1,1) noise identification on the PC (host only, Eigen).
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(wimu_identify STATIC
  arma11_fit.cpp
  order_check.cpp
  whiteness.cpp
)
target_include_directories(wimu_identify PUBLIC ${WIMU_SOURCE_ROOT})
target_link_libraries(wimu_identify PUBLIC Eigen3::Eigen)
set_property(GLOBAL APPEND PROPERTY WIMU_TOOL_LIBRARIES wimu_identify)
