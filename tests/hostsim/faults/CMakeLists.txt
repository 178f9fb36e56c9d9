wimu_gtest(hostsim_faults_test SOURCES test_fault_plan.cpp test_fault_injection.cpp
           LIBS wimu_hostsim wimu_drivers LABELS hostsim)
