# Tests of the CSV reader/writer and of the ARMA(1,1) identification.
wimu_gtest(csv_table_test SOURCES csv_table_test.cpp LIBS wimu_csv LABELS tools)
