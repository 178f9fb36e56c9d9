// The info message (unit -> host): what the unit is and how it is configured. Sent at start,
// after every change of settings and once a second. 73 payload bytes:
//
//   offset size field
//   0      4    sample_index         u32, index of the next sample these settings apply to
//   4      3    version              u8 major, minor, patch
//   7      4    build_id             u32 (e.g. first 8 hex digits of the git commit)
//   11     1    reset_cause          u8, firmware/board_services.hpp ResetCause
//   12     4    fault_pc             u32, valid when reset_cause == fault (3)
//   16     4    fault_lr             u32, valid when reset_cause == fault
//   20     4    fault_cfsr           u32, valid when reset_cause == fault
//   24     22   calibration[11]      u16 each, AC1..MD as raw EEPROM words
//   46     1    calibration_valid    u8, 1 when the calibration was read and accepted
//   47     1    oss                  u8, 0..3
//   48     1    method               u8, 0 A, 1 B, 2 C
//   49     2    ma_length            u16, samples
//   51     12   whitening b0, b1, a1 i32 each, Q2.29
//   63     4    p0_pa                i32, Pa
//   67     2    sample_rate_hz       u16
//   69     2    temperature_period   u16, samples between temperature conversions
//   71     1    can_node_id          u8
//   72     1    settings_source      u8, 0 stored, 1 defaults
#pragma once

#include <cstddef>
#include <cstdint>

#include "drivers/bmp085/bmp085_calibration.hpp"
#include "firmware/board_services.hpp"
#include "firmware/protocol/frame.hpp"
#include "firmware/settings/settings.hpp"

namespace wimu::fw::protocol {

struct InfoMessage {
  std::uint32_t sample_index = 0;
  BuildInfo build{};
  ResetReport reset{};
  std::uint16_t calibration_words[drivers::kCalibrationWords] = {};
  bool calibration_valid = false;
  settings::Settings settings{};
  std::uint16_t sample_rate_hz = settings::kSampleRateHz;
  settings::SettingsSource settings_source = settings::SettingsSource::defaults;
};

[[nodiscard]] bool operator==(const InfoMessage& a, const InfoMessage& b);

void pack(const InfoMessage& message, std::uint8_t (&payload)[kInfoPayloadBytes]);
// False (and `out` untouched) for a wrong length or an enumeration value outside its range
// (reset cause, calibration_valid, oss, method, settings source).
bool unpack(const std::uint8_t* payload, std::size_t length, InfoMessage& out);

std::size_t encode_info_frame(std::uint16_t sequence, const InfoMessage& message,
                              std::uint8_t* out, std::size_t capacity);

}  // namespace wimu::fw::protocol
