# tools/output: outputs written whole or not at all, and the input/output path checks.
wimu_gtest(output_files_test SOURCES atomic_file_test.cpp file_paths_test.cpp LIBS wimu_output wimu_csv LABELS tools)
