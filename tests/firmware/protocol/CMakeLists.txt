# firmware/protocol: framing, messages, decoder robustness, commands.
wimu_gtest(test_protocol
  SOURCES
    test_crc16.cpp
    test_cobs.cpp
    test_frame_codec.cpp
    test_messages.cpp
    test_decoder_robustness.cpp
    test_commands.cpp
    test_seed_corpus.cpp
  LIBS wimu_protocol
  LABELS firmware protocol)
target_compile_definitions(test_protocol PRIVATE
  WIMU_FUZZ_ROOT="${WIMU_SOURCE_ROOT}/tests/fuzz")

# tools/capture (host library), tested here with the protocol it decodes.
wimu_gtest(test_capture
  SOURCES test_capture.cpp
  LIBS wimu_capture
  LABELS tools protocol)

wimu_benchmark(bench_protocol SOURCES bench_protocol.cpp LIBS wimu_protocol)
