// libFuzzer target: arbitrary command payloads into the unit's command parser, and the same
// bytes as a command frame through the unit's decoder. Checks, on every input:
//   - no crash, no UB (ASan + UBSan);
//   - a refused command leaves the output untouched;
//   - an accepted command packs back to exactly the input bytes, and applying it to valid
//     settings gives settings that still pass every check (a command can never put the unit
//     into a state the validation would refuse).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "firmware/protocol/command.hpp"
#include "firmware/protocol/frame_decoder.hpp"
#include "firmware/protocol/reply_message.hpp"
#include "firmware/settings/settings_validation.hpp"

namespace fp = wimu::fw::protocol;
namespace fs = wimu::fw::settings;

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

void check_payload(const std::uint8_t* data, std::size_t size) {
  const fp::Command sentinel = fp::make_set_temperature_period(1234);
  fp::Command out = sentinel;
  const fp::ReplyStatus status = fp::parse_command(data, size, out);
  require(static_cast<std::uint8_t>(status) <= fp::kLastReplyStatus);
  if (status != fp::ReplyStatus::ok) {
    require(out == sentinel);
    return;
  }
  std::uint8_t again[fp::kCommandMaxPayloadBytes];
  const std::size_t n = fp::pack(out, again);
  require(n == size && std::memcmp(again, data, size) == 0);
  fs::Settings settings;
  fp::apply_to_settings(out, settings);
  require(fs::check_settings(settings) == fs::SettingStatus::ok);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  check_payload(data, size);
  // The same bytes as the payload of a command frame, through the unit's decoder.
  if (size >= fp::kCommandMinPayloadBytes && size <= fp::kCommandMaxPayloadBytes) {
    std::uint8_t wire[fp::kMaxWireFrameBytes];
    const std::size_t n = fp::encode_frame(fp::MessageType::command, 77, data, size, wire, sizeof wire);
    require(n > 0);
    fp::FrameDecoder decoder(fp::kHostToUnitTypes);
    int frames = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (decoder.push(wire[i]) != fp::DecodeResult::frame) continue;
      ++frames;
      const fp::Frame& f = decoder.frame();
      fp::Command command;
      const fp::ReplyMessage reply = fp::make_reply(f, fp::parse_command(f.payload, f.payload_length, command));
      require(reply.command_sequence == 77 && reply.command_id == data[0]);
    }
    require(frames == 1);
  }
  return 0;
}
