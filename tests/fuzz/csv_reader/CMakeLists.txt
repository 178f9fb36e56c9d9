# The CSV reader under libFuzzer, seeded with small files of each kind the tools read.
wimu_fuzzer(csv_reader_fuzzer SOURCES csv_reader_fuzzer.cpp LIBS wimu_csv
            CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
