# The command parser under libFuzzer, seeded with every command, good and bad (corpus/, made
# by make_seeds.py).
wimu_fuzzer(command_parser_fuzzer SOURCES command_parser_fuzzer.cpp LIBS wimu_protocol
            CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
