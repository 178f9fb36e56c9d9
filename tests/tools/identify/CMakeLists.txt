# Tests of the CSV reader/writer and of the ARMA(1,1) identification.
wimu_gtest(csv_table_test SOURCES csv_table_test.cpp LIBS wimu_csv LABELS tools)
wimu_gtest(arma11_fit_test SOURCES arma11_fit_test.cpp LIBS wimu_identify LABELS tools)
wimu_gtest(whiteness_order_test SOURCES whiteness_order_test.cpp LIBS wimu_identify LABELS tools)
wimu_gtest(identification_test SOURCES identification_test.cpp LIBS wimu_identify LABELS tools)
wimu_gtest(statistics_test SOURCES statistics_test.cpp LIBS wimu_identify LABELS tools)
