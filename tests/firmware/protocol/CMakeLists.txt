# firmware/protocol: framing, messages, decoder robustness, commands.
# The protocol links the DSP's whitening constants (settings defaults); until
# dsp/whitening_filter.cpp lands this suite cannot link, so it waits for it.
if(NOT EXISTS ${WIMU_SOURCE_ROOT}/dsp/whitening_filter.cpp)
  message(STATUS "tests/firmware/protocol: waiting for dsp/whitening_filter.cpp")
  return()
endif()
wimu_gtest(test_protocol
  SOURCES
    test_crc16.cpp
    test_cobs.cpp
    test_frame_codec.cpp
    test_messages.cpp
    test_decoder_robustness.cpp
  LIBS wimu_protocol
  LABELS firmware protocol)
