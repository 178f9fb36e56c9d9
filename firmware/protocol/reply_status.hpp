// The status a reply carries: ack, or why a command was refused (nothing was changed).
#pragma once

#include <cstdint>

namespace wimu::fw::protocol {

enum class ReplyStatus : std::uint8_t {
  ok = 0,                         // ack: done
  unknown_command = 1,            // id not defined by this protocol version
  malformed = 2,                  // payload length wrong for the command
  out_of_range = 3,               // an argument outside its documented range
  oss_exceeds_sample_period = 4,  // valid oss, but its conversions do not fit 50 Hz (oss 3)
  storage_failed = 5,             // save_settings: the store failed (old settings kept)
  not_applied = 6,                // valid, but the unit could not apply it (driver/DSP refused)
  filter_gain_out_of_range = 7,   // set_filter: stable, but DC gain outside [1/64, 1.99]
};
inline constexpr std::uint8_t kLastReplyStatus =
    static_cast<std::uint8_t>(ReplyStatus::filter_gain_out_of_range);

[[nodiscard]] const char* to_string(ReplyStatus status);

}  // namespace wimu::fw::protocol
