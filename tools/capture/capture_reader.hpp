// Reads a capture (the raw byte stream the unit sent over its UART, as `wimu sim --out`
// writes it) into decoded messages with their positions, plus what was lost: the frame
// decoder's rejection counters, payloads that passed the CRC but not their message's checks,
// and the frames missing from the unit's sequence numbers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "firmware/protocol/event_message.hpp"
#include "firmware/protocol/frame_decoder.hpp"
#include "firmware/protocol/info_message.hpp"
#include "firmware/protocol/reply_message.hpp"
#include "firmware/protocol/sample_message.hpp"

namespace wimu::tools::capture {

using Message = std::variant<fw::protocol::SampleMessage, fw::protocol::InfoMessage,
                             fw::protocol::EventMessage, fw::protocol::ReplyMessage>;

struct DecodedMessage {
  std::size_t begin_offset = 0;  // file offset of the frame's first byte
  std::size_t end_offset = 0;    // file offset of its delimiter
  std::uint16_t sequence = 0;
  Message message;
};

// A frame that passed the CRC but whose content no unit sends: skipped, with where and why.
struct RefusedPayload {
  std::size_t begin_offset = 0;  // file offset of the frame's first byte
  std::uint16_t sequence = 0;
  fw::protocol::MessageType type = fw::protocol::MessageType::sample;
  std::string reason;  // "sample_rate_hz is 0"
};

struct CaptureStats {
  fw::protocol::DecoderStats decoder{};
  // Frames with a good CRC whose payload was refused: by unpack(), or an info frame whose
  // values no unit sends (a rate of 0, a setting out of its range, a calibration claimed valid
  // with a word a good EEPROM read never gives), which would otherwise reach the host's
  // arithmetic as a divisor of 0 or a pipeline it cannot configure.
  std::uint32_t payload_errors = 0;
  // Frames missing between consecutive good frames (forward gaps of the 16-bit sequence
  // number below 32768; a larger jump is a discontinuity, e.g. the unit restarted).
  std::uint64_t frames_lost = 0;
  std::uint32_t discontinuities = 0;
  std::size_t trailing_bytes = 0;      // an unterminated partial frame at the end of the file
  std::size_t total_bytes = 0;
  std::uint32_t samples = 0;
  std::uint32_t infos = 0;
  std::uint32_t events = 0;
  std::uint32_t replies = 0;

  [[nodiscard]] bool clean() const {
    return decoder.frames_rejected() == 0 && payload_errors == 0 && frames_lost == 0 &&
           discontinuities == 0 && trailing_bytes == 0;
  }
};

struct Capture {
  std::vector<DecodedMessage> messages;
  CaptureStats stats;
  std::vector<RefusedPayload> refused;  // one per payload error, in stream order
};

// Decodes a whole byte stream.
[[nodiscard]] Capture decode_capture(const std::uint8_t* bytes, std::size_t length);
[[nodiscard]] Capture decode_capture(const std::vector<std::uint8_t>& bytes);
// Reads and decodes a capture file ("-" reads stdin). Throws wimu::tools::Error when the
// file cannot be read.
[[nodiscard]] Capture read_capture_file(const std::string& path);

// One line for stderr, e.g. "12345 frames (12000 samples, 247 info, 98 events, 0 replies);
// lost 3 frames; rejected 2 (bad crc 1, bad cobs 1), 61 bytes discarded".
[[nodiscard]] std::string describe(const CaptureStats& stats);
// The same, followed by the offset and reason of the first refused payloads.
[[nodiscard]] std::string describe(const Capture& capture);
// "byte 1234: info frame (sequence 7) skipped: sample_rate_hz is 0"
[[nodiscard]] std::string describe(const RefusedPayload& refused);

// The newest info message with a valid calibration, or nullptr.
[[nodiscard]] const fw::protocol::InfoMessage* latest_calibrated_info(const Capture& capture);

}  // namespace wimu::tools::capture
