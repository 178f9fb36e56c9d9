#include "firmware/protocol/info_message.hpp"

#include "firmware/protocol/byte_order.hpp"

namespace wimu::fw::protocol {

bool operator==(const InfoMessage& a, const InfoMessage& b) {
  for (std::size_t i = 0; i < drivers::kCalibrationWords; ++i) {
    if (a.calibration_words[i] != b.calibration_words[i]) {
      return false;
    }
  }
  return a.sample_index == b.sample_index && a.build.version_major == b.build.version_major &&
         a.build.version_minor == b.build.version_minor &&
         a.build.version_patch == b.build.version_patch && a.build.build_id == b.build.build_id &&
         a.reset.cause == b.reset.cause && a.reset.fault_pc == b.reset.fault_pc &&
         a.reset.fault_lr == b.reset.fault_lr && a.reset.fault_cfsr == b.reset.fault_cfsr &&
         a.calibration_valid == b.calibration_valid && a.settings == b.settings &&
         a.sample_rate_hz == b.sample_rate_hz && a.settings_source == b.settings_source;
}

void pack(const InfoMessage& message, std::uint8_t (&payload)[kInfoPayloadBytes]) {
  put_u32(&payload[0], message.sample_index);
  payload[4] = message.build.version_major;
  payload[5] = message.build.version_minor;
  payload[6] = message.build.version_patch;
  put_u32(&payload[7], message.build.build_id);
  payload[11] = static_cast<std::uint8_t>(message.reset.cause);
  put_u32(&payload[12], message.reset.fault_pc);
  put_u32(&payload[16], message.reset.fault_lr);
  put_u32(&payload[20], message.reset.fault_cfsr);
  for (std::size_t i = 0; i < drivers::kCalibrationWords; ++i) {
    put_u16(&payload[24 + 2 * i], message.calibration_words[i]);
  }
  payload[46] = message.calibration_valid ? 1 : 0;
  const settings::Settings& s = message.settings;
  payload[47] = s.oss;
  payload[48] = static_cast<std::uint8_t>(s.method);
  put_u16(&payload[49], s.ma_length);
  put_i32(&payload[51], s.whitening.b0_q29);
  put_i32(&payload[55], s.whitening.b1_q29);
  put_i32(&payload[59], s.whitening.a1_q29);
  put_i32(&payload[63], s.p0_pa);
  put_u16(&payload[67], message.sample_rate_hz);
  put_u16(&payload[69], s.temperature_period_samples);
  payload[71] = s.can_node_id;
  payload[72] = static_cast<std::uint8_t>(message.settings_source);
}

bool unpack(const std::uint8_t* payload, std::size_t length, InfoMessage& out) {
  if (length != kInfoPayloadBytes || payload[11] > static_cast<std::uint8_t>(ResetCause::unknown) ||
      payload[46] > 1 || payload[47] > 3 || payload[48] > 2 || payload[72] > 1) {
    return false;
  }
  InfoMessage m;
  m.sample_index = get_u32(&payload[0]);
  m.build.version_major = payload[4];
  m.build.version_minor = payload[5];
  m.build.version_patch = payload[6];
  m.build.build_id = get_u32(&payload[7]);
  m.reset.cause = static_cast<ResetCause>(payload[11]);
  m.reset.fault_pc = get_u32(&payload[12]);
  m.reset.fault_lr = get_u32(&payload[16]);
  m.reset.fault_cfsr = get_u32(&payload[20]);
  for (std::size_t i = 0; i < drivers::kCalibrationWords; ++i) {
    m.calibration_words[i] = get_u16(&payload[24 + 2 * i]);
  }
  m.calibration_valid = payload[46] == 1;
  m.settings.oss = payload[47];
  m.settings.method = static_cast<dsp::Method>(payload[48]);
  m.settings.ma_length = get_u16(&payload[49]);
  m.settings.whitening.b0_q29 = get_i32(&payload[51]);
  m.settings.whitening.b1_q29 = get_i32(&payload[55]);
  m.settings.whitening.a1_q29 = get_i32(&payload[59]);
  m.settings.p0_pa = get_i32(&payload[63]);
  m.sample_rate_hz = get_u16(&payload[67]);
  m.settings.temperature_period_samples = get_u16(&payload[69]);
  m.settings.can_node_id = payload[71];
  m.settings_source = static_cast<settings::SettingsSource>(payload[72]);
  out = m;
  return true;
}

std::size_t encode_info_frame(std::uint16_t sequence, const InfoMessage& message,
                              std::uint8_t* out, std::size_t capacity) {
  std::uint8_t payload[kInfoPayloadBytes];
  pack(message, payload);
  return encode_frame(MessageType::info, sequence, payload, kInfoPayloadBytes, out, capacity);
}

}  // namespace wimu::fw::protocol
