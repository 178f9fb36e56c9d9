# The frame decoder under libFuzzer, seeded with valid frames of every type, a stream of
# several, and damaged ones (corpus/, made by make_seeds.py).
wimu_fuzzer(frame_decoder_fuzzer SOURCES frame_decoder_fuzzer.cpp LIBS wimu_protocol
            CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
