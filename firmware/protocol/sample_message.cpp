#include "firmware/protocol/sample_message.hpp"

#include "firmware/protocol/byte_order.hpp"

namespace wimu::fw::protocol {

namespace {
constexpr unsigned kOssShift = 19;
constexpr unsigned kMethodShift = 21;
constexpr std::uint32_t kReservedBit = 1u << 23;
}  // namespace

bool operator==(const SampleMessage& a, const SampleMessage& b) {
  return a.sample_index == b.sample_index && a.ut == b.ut && a.up == b.up && a.oss == b.oss &&
         a.method == b.method && a.temperature_dc == b.temperature_dc &&
         a.pressure_pa == b.pressure_pa && a.altitude_q16_m == b.altitude_q16_m &&
         a.relative_q16_m == b.relative_q16_m && a.flags == b.flags;
}

void pack(const SampleMessage& message, std::uint8_t (&payload)[kSamplePayloadBytes]) {
  const std::uint32_t method = static_cast<std::uint8_t>(message.method) <= 2
                                   ? static_cast<std::uint32_t>(message.method)
                                   : 3u;
  const std::uint32_t packed = (message.up & kMaxWireUp) |
                               ((static_cast<std::uint32_t>(message.oss) & 3u) << kOssShift) |
                               (method << kMethodShift);
  put_u32(&payload[0], message.sample_index);
  put_u16(&payload[4], message.ut);
  put_u24(&payload[6], packed);
  put_i16(&payload[9], message.temperature_dc);
  put_u24(&payload[11], static_cast<std::uint32_t>(saturate_pressure_pa(message.pressure_pa)));
  put_i32(&payload[14], message.altitude_q16_m);
  put_i32(&payload[18], message.relative_q16_m);
  put_u16(&payload[22], message.flags);
}

bool unpack(const std::uint8_t* payload, std::size_t length, SampleMessage& out) {
  if (length != kSamplePayloadBytes) {
    return false;
  }
  const std::uint32_t packed = get_u24(&payload[6]);
  const std::uint32_t up = packed & kMaxWireUp;
  const auto oss = static_cast<std::uint8_t>((packed >> kOssShift) & 3u);
  const auto method = static_cast<std::uint8_t>((packed >> kMethodShift) & 3u);
  if ((packed & kReservedBit) != 0 || method > 2 || up >= (1u << (16u + oss))) {
    return false;
  }
  out.sample_index = get_u32(&payload[0]);
  out.ut = get_u16(&payload[4]);
  out.up = up;
  out.oss = oss;
  out.method = static_cast<dsp::Method>(method);
  out.temperature_dc = get_i16(&payload[9]);
  out.pressure_pa = static_cast<std::int32_t>(get_u24(&payload[11]));
  out.altitude_q16_m = get_i32(&payload[14]);
  out.relative_q16_m = get_i32(&payload[18]);
  out.flags = get_u16(&payload[22]);
  return true;
}

std::size_t encode_sample_frame(std::uint16_t sequence, const SampleMessage& message,
                                std::uint8_t* out, std::size_t capacity) {
  std::uint8_t payload[kSamplePayloadBytes];
  pack(message, payload);
  return encode_frame(MessageType::sample, sequence, payload, kSamplePayloadBytes, out, capacity);
}

}  // namespace wimu::fw::protocol
