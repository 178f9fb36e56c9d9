#include "firmware/protocol/frame.hpp"

#include "firmware/protocol/byte_order.hpp"
#include "firmware/protocol/crc16.hpp"

namespace wimu::fw::protocol {

bool is_known_type(std::uint8_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::sample:
    case MessageType::info:
    case MessageType::event:
    case MessageType::reply:
    case MessageType::command:
      return true;
  }
  return false;
}

bool payload_length_ok(MessageType type, std::size_t payload_bytes) {
  switch (type) {
    case MessageType::sample:
      return payload_bytes == kSamplePayloadBytes;
    case MessageType::info:
      return payload_bytes == kInfoPayloadBytes;
    case MessageType::event:
      return payload_bytes == kEventPayloadBytes;
    case MessageType::reply:
      return payload_bytes == kReplyPayloadBytes;
    case MessageType::command:
      return payload_bytes >= kCommandMinPayloadBytes && payload_bytes <= kCommandMaxPayloadBytes;
  }
  return false;
}

std::size_t encode_frame(MessageType type, std::uint16_t sequence, const std::uint8_t* payload,
                         std::size_t payload_length, std::uint8_t* out, std::size_t capacity) {
  if (!payload_length_ok(type, payload_length)) {
    return 0;
  }
  std::uint8_t raw[kMaxRawFrameBytes];
  raw[0] = static_cast<std::uint8_t>(type);
  raw[1] = kProtocolVersion;
  put_u16(&raw[2], sequence);
  for (std::size_t i = 0; i < payload_length; ++i) {
    raw[kFrameHeaderBytes + i] = payload[i];
  }
  const std::size_t crc_at = kFrameHeaderBytes + payload_length;
  put_u16(&raw[crc_at], crc16_ccitt_false(raw, crc_at));
  const std::size_t raw_length = crc_at + kFrameCrcBytes;
  if (capacity < 1) {
    return 0;
  }
  const std::size_t encoded = cobs_encode(raw, raw_length, out, capacity - 1);
  if (encoded == 0) {
    return 0;
  }
  out[encoded] = kFrameDelimiter;
  return encoded + 1;
}

}  // namespace wimu::fw::protocol
