// Helpers shared by the protocol tests: feed bytes to a decoder, collect frames.
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/protocol/frame_decoder.hpp"

namespace wimu::fw::protocol::test {

struct OwnedFrame {
  MessageType type = MessageType::sample;
  std::uint16_t sequence = 0;
  std::vector<std::uint8_t> payload;
  bool operator==(const OwnedFrame& other) const {
    return type == other.type && sequence == other.sequence && payload == other.payload;
  }
};

inline std::vector<OwnedFrame> decode_all(FrameDecoder& decoder,
                                          const std::vector<std::uint8_t>& bytes) {
  std::vector<OwnedFrame> frames;
  for (const std::uint8_t b : bytes) {
    if (decoder.push(b) == DecodeResult::frame) {
      const Frame& f = decoder.frame();
      frames.push_back({f.type, f.sequence,
                        std::vector<std::uint8_t>(f.payload, f.payload + f.payload_length)});
    }
  }
  return frames;
}

inline std::vector<std::uint8_t> encode(MessageType type, std::uint16_t sequence,
                                        const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out(kMaxWireFrameBytes);
  const std::size_t n =
      encode_frame(type, sequence, payload.data(), payload.size(), out.data(), out.size());
  out.resize(n);
  return out;
}

}  // namespace wimu::fw::protocol::test
