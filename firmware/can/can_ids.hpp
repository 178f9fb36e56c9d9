// The 11-bit identifiers of the WIMU CAN mapping (docs/can.md, docs/wimu.dbc).
//
//   identifier          message          sent
//   0x180 + node_id     sample_relative  every sample (highest priority: what consumers use)
//   0x280 + node_id     sample_absolute  every sample
//   0x380 + node_id     sample_time      every sample
//   0x480 + node_id     status           once a second
//   0x700 + node_id     info             at start, after a change of settings, once a second
//
// The layout follows CANopen's predefined connection set (function code in bits 10..7, node id
// in bits 6..0), so a CAN bus analyser shows the unit like a node and several units (each with
// its own node id, 1..127) share one bus without identifier clashes. The unit is not a CANopen
// device: it has no NMT, SDO or object dictionary.
#pragma once

#include <cstdint>

namespace wimu::fw::can {

inline constexpr std::uint8_t kDefaultNodeId = 0x10;
inline constexpr std::uint8_t kMinNodeId = 1;    // 0 is CANopen's broadcast address
inline constexpr std::uint8_t kMaxNodeId = 127;  // 7 bits
inline constexpr std::uint32_t kDefaultBitrate = 500000;  // bit/s
inline constexpr std::uint8_t kFrameBytes = 8;   // every message is a full classic frame

enum class CanMessage : std::uint8_t {
  sample_relative = 0,
  sample_absolute = 1,
  sample_time = 2,
  status = 3,
  info = 4,
};
inline constexpr std::uint8_t kMessageKinds = 5;

[[nodiscard]] constexpr bool valid_node_id(std::uint8_t node_id) {
  return node_id >= kMinNodeId && node_id <= kMaxNodeId;
}

[[nodiscard]] constexpr std::uint32_t function_code(CanMessage message) {
  switch (message) {
    case CanMessage::sample_relative: return 0x180u;
    case CanMessage::sample_absolute: return 0x280u;
    case CanMessage::sample_time: return 0x380u;
    case CanMessage::status: return 0x480u;
    case CanMessage::info: return 0x700u;
  }
  return 0u;
}

// The identifier of `message` from node `node_id` (which must be valid_node_id()).
[[nodiscard]] constexpr std::uint32_t can_id(CanMessage message, std::uint8_t node_id) {
  return function_code(message) | (node_id & 0x7Fu);
}

// Splits a standard identifier into message and node; false when it is none of ours.
[[nodiscard]] constexpr bool classify_can_id(std::uint32_t id, CanMessage& message,
                                             std::uint8_t& node_id) {
  if (id > 0x7FFu) return false;
  const std::uint8_t node = static_cast<std::uint8_t>(id & 0x7Fu);
  if (!valid_node_id(node)) return false;
  for (std::uint8_t k = 0; k < kMessageKinds; ++k) {
    const auto candidate = static_cast<CanMessage>(k);
    if ((id & 0x780u) == function_code(candidate)) {
      message = candidate;
      node_id = node;
      return true;
    }
  }
  return false;
}

}  // namespace wimu::fw::can
