// The `flags` bit mask carried by every sample (telemetry sample frame, samples CSV `flags`).
// Bits 0..9 are the BMP085 driver's health bits, unchanged; bits 10..15 are the application's.
// docs/protocol.md lists them for users; tests/firmware checks the two stay in step.
#pragma once

#include <cstdint>

#include "drivers/bmp085/bmp085_acquisition.hpp"

namespace wimu::fw::sample_flags {

inline constexpr std::uint16_t kBusError = drivers::bmp085_health::kBusError;                      // 0x0001
inline constexpr std::uint16_t kRetried = drivers::bmp085_health::kRetried;                        // 0x0002
inline constexpr std::uint16_t kSensorNotReady = drivers::bmp085_health::kNotReady;                // 0x0004
inline constexpr std::uint16_t kCalibrationInvalid = drivers::bmp085_health::kCalibrationInvalid;  // 0x0008
inline constexpr std::uint16_t kOutOfRange = drivers::bmp085_health::kOutOfRange;                  // 0x0010
inline constexpr std::uint16_t kStuck = drivers::bmp085_health::kStuck;                            // 0x0020
inline constexpr std::uint16_t kLate = drivers::bmp085_health::kLate;                              // 0x0040
inline constexpr std::uint16_t kCompensationError = drivers::bmp085_health::kCompensationError;    // 0x0080
inline constexpr std::uint16_t kWrongChipId = drivers::bmp085_health::kWrongChipId;                // 0x0100
inline constexpr std::uint16_t kOverrun = drivers::bmp085_health::kOverrun;                        // 0x0200
inline constexpr std::uint16_t kRelativeNotValid = 1u << 10;  // bias capture not complete yet
inline constexpr std::uint16_t kTemperatureFresh = 1u << 11;  // UT was read in this sample
inline constexpr std::uint16_t kFramesDropped = 1u << 12;     // telemetry frames were dropped since the last sample
inline constexpr std::uint16_t kSettingsDefault = 1u << 13;   // no valid stored record in use: defaults
inline constexpr std::uint16_t kFaultRecovered = 1u << 14;    // the unit restarted after a fault or watchdog reset
inline constexpr std::uint16_t kNoData = 1u << 15;            // temperature, pressure and altitudes are not valid

}  // namespace wimu::fw::sample_flags
