wimu_gtest(test_application SOURCES test_application.cpp LIBS wimu_app wimu_hostsim)
