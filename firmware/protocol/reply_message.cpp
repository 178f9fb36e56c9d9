#include "firmware/protocol/reply_message.hpp"

#include "firmware/protocol/byte_order.hpp"

namespace wimu::fw::protocol {

bool operator==(const ReplyMessage& a, const ReplyMessage& b) {
  return a.command_sequence == b.command_sequence && a.command_id == b.command_id &&
         a.status == b.status;
}

ReplyMessage make_reply(const Frame& command_frame, ReplyStatus status) {
  ReplyMessage reply;
  reply.command_sequence = command_frame.sequence;
  reply.command_id = command_frame.payload_length > 0 ? command_frame.payload[0] : 0;
  reply.status = status;
  return reply;
}

void pack(const ReplyMessage& message, std::uint8_t (&payload)[kReplyPayloadBytes]) {
  put_u16(&payload[0], message.command_sequence);
  payload[2] = message.command_id;
  payload[3] = static_cast<std::uint8_t>(message.status);
}

bool unpack(const std::uint8_t* payload, std::size_t length, ReplyMessage& out) {
  if (length != kReplyPayloadBytes || payload[3] > kLastReplyStatus) {
    return false;
  }
  out.command_sequence = get_u16(&payload[0]);
  out.command_id = payload[2];
  out.status = static_cast<ReplyStatus>(payload[3]);
  return true;
}

std::size_t encode_reply_frame(std::uint16_t sequence, const ReplyMessage& message,
                               std::uint8_t* out, std::size_t capacity) {
  std::uint8_t payload[kReplyPayloadBytes];
  pack(message, payload);
  return encode_frame(MessageType::reply, sequence, payload, kReplyPayloadBytes, out, capacity);
}

}  // namespace wimu::fw::protocol
