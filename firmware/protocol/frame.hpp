// The telemetry frame (docs/protocol.md). Before COBS, a frame is
//   type (u8) | version (u8) | sequence (u16) | payload (type-dependent length) | CRC-16 (u16)
// little-endian, the CRC being CRC-16/CCITT-FALSE over type..payload. The frame is then COBS
// encoded and followed by one 0x00 delimiter. Each direction numbers its frames with its own
// 16-bit sequence counter (all message types share it), so a receiver counts lost frames from
// the gaps.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/protocol/cobs.hpp"

namespace wimu::fw::protocol {

inline constexpr std::uint8_t kProtocolVersion = 1;

enum class MessageType : std::uint8_t {
  sample = 0x01,   // unit -> host, 50 Hz
  info = 0x02,     // unit -> host, at start, after every change, every second
  event = 0x03,    // unit -> host, faults and counters
  reply = 0x04,    // unit -> host, the answer to one command
  command = 0x10,  // host -> unit
};

// Payload lengths. Every type has one exact length except commands, whose length depends on
// the command (the command parser checks it, so a malformed command still gets a reply).
inline constexpr std::size_t kSamplePayloadBytes = 24;
inline constexpr std::size_t kInfoPayloadBytes = 73;
inline constexpr std::size_t kEventPayloadBytes = 57;
inline constexpr std::size_t kReplyPayloadBytes = 4;
inline constexpr std::size_t kCommandMinPayloadBytes = 1;
inline constexpr std::size_t kCommandMaxPayloadBytes = 13;

inline constexpr std::size_t kMaxPayloadBytes = kInfoPayloadBytes;
inline constexpr std::size_t kFrameHeaderBytes = 4;
inline constexpr std::size_t kFrameCrcBytes = 2;
inline constexpr std::size_t kFrameOverheadBytes = kFrameHeaderBytes + kFrameCrcBytes;
// Before COBS.
inline constexpr std::size_t kMaxRawFrameBytes = kMaxPayloadBytes + kFrameOverheadBytes;
// On the wire: COBS-encoded frame plus the delimiter.
inline constexpr std::size_t kMaxWireFrameBytes = cobs_max_encoded_size(kMaxRawFrameBytes) + 1;

[[nodiscard]] constexpr std::size_t wire_size_for_payload(std::size_t payload_bytes) {
  return cobs_max_encoded_size(payload_bytes + kFrameOverheadBytes) + 1;
}

// The bound: a sample frame on the wire, COBS overhead and delimiter included.
inline constexpr std::size_t kSampleWireBytes = wire_size_for_payload(kSamplePayloadBytes);
static_assert(kSampleWireBytes <= 32, "a sample frame must fit 32 bytes on the wire");

// True for the types this version of the protocol defines.
[[nodiscard]] bool is_known_type(std::uint8_t type);

// Bit for `type` in a FrameDecoder's accepted-type mask.
[[nodiscard]] constexpr std::uint32_t type_bit(MessageType type) {
  return 1u << (static_cast<std::uint8_t>(type) & 0x1Fu);
}
inline constexpr std::uint32_t kUnitToHostTypes = type_bit(MessageType::sample) |
                                                  type_bit(MessageType::info) |
                                                  type_bit(MessageType::event) |
                                                  type_bit(MessageType::reply);
inline constexpr std::uint32_t kHostToUnitTypes = type_bit(MessageType::command);
inline constexpr std::uint32_t kAllTypes = kUnitToHostTypes | kHostToUnitTypes;

// True when `payload_bytes` is a valid payload length for `type`.
[[nodiscard]] bool payload_length_ok(MessageType type, std::size_t payload_bytes);

// A decoded frame; `payload` points into the decoder's buffer (valid until its next push()).
struct Frame {
  MessageType type = MessageType::sample;
  std::uint8_t version = kProtocolVersion;
  std::uint16_t sequence = 0;
  const std::uint8_t* payload = nullptr;
  std::size_t payload_length = 0;
};

// Encodes one frame (header, payload, CRC, COBS, delimiter) into `out`. Returns the number of
// bytes written, or 0 (nothing usable written) when `capacity` is too small or the payload
// length is invalid for the type.
std::size_t encode_frame(MessageType type, std::uint16_t sequence, const std::uint8_t* payload,
                         std::size_t payload_length, std::uint8_t* out, std::size_t capacity);

}  // namespace wimu::fw::protocol
