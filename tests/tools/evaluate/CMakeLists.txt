# `wimu evaluate`: RMSE, plateaus, lag.
wimu_gtest(evaluation_test SOURCES evaluation_test.cpp LIBS wimu_identify LABELS tools)
