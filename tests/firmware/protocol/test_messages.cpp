#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "firmware/protocol/event_message.hpp"
#include "firmware/protocol/frame_decoder.hpp"
#include "firmware/protocol/info_message.hpp"
#include "firmware/protocol/reply_message.hpp"
#include "firmware/protocol/sample_message.hpp"
#include "firmware/sample_flags.hpp"

namespace wimu::fw::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Encodes with `encode_fn`, decodes the wire bytes, unpacks: the message must come back equal.
template <typename Message, typename EncodeFn>
Message wire_round_trip(const Message& message, EncodeFn encode_fn, MessageType type,
                        std::size_t* wire_size = nullptr) {
  std::uint8_t wire[kMaxWireFrameBytes];
  const std::size_t n = encode_fn(321, message, wire, sizeof wire);
  EXPECT_GT(n, 0u);
  if (wire_size != nullptr) *wire_size = n;
  FrameDecoder decoder;
  Message out{};
  int frames = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (decoder.push(wire[i]) == DecodeResult::frame) {
      ++frames;
      EXPECT_EQ(decoder.frame().type, type);
      EXPECT_EQ(decoder.frame().sequence, 321);
      EXPECT_TRUE(unpack(decoder.frame().payload, decoder.frame().payload_length, out));
    }
  }
  EXPECT_EQ(frames, 1);
  return out;
}

SampleMessage datasheet_sample() {
  SampleMessage m;
  m.sample_index = 0x01020304;
  m.ut = 27898;
  m.up = 23843;
  m.oss = 0;
  m.method = dsp::Method::c;
  m.temperature_dc = 150;
  m.pressure_pa = 69964;
  m.altitude_q16_m = 0x00010000;
  m.relative_q16_m = -1;
  m.flags = sample_flags::kTemperatureFresh;
  return m;
}

TEST(SampleMessage, PayloadBytesByHand) {
  std::uint8_t payload[kSamplePayloadBytes];
  pack(datasheet_sample(), payload);
  // UP 0x5D23 | oss 0 << 19 | method 2 << 21 = 0x405D23; pressure 69964 = 0x01114C.
  const Bytes expected{0x04, 0x03, 0x02, 0x01, 0xFA, 0x6C, 0x23, 0x5D, 0x40, 0x96, 0x00, 0x4C,
                       0x11, 0x01, 0x00, 0x00, 0x01, 0x00, 0xFF, 0xFF, 0xFF, 0xFF, 0x00, 0x08};
  EXPECT_EQ(Bytes(payload, payload + kSamplePayloadBytes), expected);
}

TEST(SampleMessage, PackedFieldAtOss3Extremes) {
  SampleMessage m;
  m.up = (1u << 19) - 1;
  m.oss = 3;
  m.method = dsp::Method::b;
  std::uint8_t payload[kSamplePayloadBytes];
  pack(m, payload);
  // 0x7FFFF | 3 << 19 | 1 << 21 = 0x3FFFFF.
  EXPECT_EQ(payload[6], 0xFF);
  EXPECT_EQ(payload[7], 0xFF);
  EXPECT_EQ(payload[8], 0x3F);
}

TEST(SampleMessage, RoundTripAndWireBoundForWorstCaseValues) {
  std::vector<SampleMessage> cases{datasheet_sample(), SampleMessage{}};
  // Every extreme of every field, in every oss and method.
  for (std::uint8_t oss = 0; oss <= 3; ++oss) {
    for (const dsp::Method method : {dsp::Method::a, dsp::Method::b, dsp::Method::c}) {
      for (const bool high : {false, true}) {
        SampleMessage m;
        m.sample_index = high ? 0xFFFFFFFFu : 0;
        m.ut = high ? 0xFFFF : 0;
        m.up = high ? (1u << (16 + oss)) - 1 : 0;
        m.oss = oss;
        m.method = method;
        m.temperature_dc = high ? std::numeric_limits<std::int16_t>::max()
                                : std::numeric_limits<std::int16_t>::min();
        m.pressure_pa = high ? kMaxWirePressurePa : 0;
        m.altitude_q16_m = high ? std::numeric_limits<std::int32_t>::max()
                                : std::numeric_limits<std::int32_t>::min();
        m.relative_q16_m = high ? std::numeric_limits<std::int32_t>::min()
                                : std::numeric_limits<std::int32_t>::max();
        m.flags = high ? 0xFFFF : 0;
        cases.push_back(m);
      }
    }
  }
  std::mt19937 engine(5);
  auto rng = [&engine] { return static_cast<std::uint32_t>(engine()); };
  for (int i = 0; i < 2000; ++i) {
    SampleMessage m;
    m.sample_index = rng();
    m.ut = static_cast<std::uint16_t>(rng());
    m.oss = static_cast<std::uint8_t>(rng() % 4);
    m.up = rng() % (1u << (16 + m.oss));
    m.method = static_cast<dsp::Method>(rng() % 3);
    m.temperature_dc = static_cast<std::int16_t>(rng());
    m.pressure_pa = static_cast<std::int32_t>(rng() % (1u << 24));
    m.altitude_q16_m = static_cast<std::int32_t>(rng());
    m.relative_q16_m = static_cast<std::int32_t>(rng());
    m.flags = static_cast<std::uint16_t>(rng());
    cases.push_back(m);
  }
  for (const SampleMessage& m : cases) {
    std::size_t wire_size = 0;
    const SampleMessage back = wire_round_trip(m, encode_sample_frame, MessageType::sample, &wire_size);
    EXPECT_TRUE(back == m);
    EXPECT_LE(wire_size, 32u);
  }
}

TEST(SampleMessage, SaturationIsTheDocumentedClamp) {
  EXPECT_EQ(saturate_temperature_dc(150), 150);
  EXPECT_EQ(saturate_temperature_dc(-400), -400);
  EXPECT_EQ(saturate_temperature_dc(32767), 32767);
  EXPECT_EQ(saturate_temperature_dc(32768), 32767);
  EXPECT_EQ(saturate_temperature_dc(std::numeric_limits<std::int32_t>::max()), 32767);
  EXPECT_EQ(saturate_temperature_dc(-32769), -32768);
  EXPECT_EQ(saturate_temperature_dc(std::numeric_limits<std::int32_t>::min()), -32768);
  EXPECT_EQ(saturate_pressure_pa(69964), 69964);
  EXPECT_EQ(saturate_pressure_pa(-1), 0);
  EXPECT_EQ(saturate_pressure_pa(std::numeric_limits<std::int32_t>::min()), 0);
  EXPECT_EQ(saturate_pressure_pa(16777215), 16777215);
  EXPECT_EQ(saturate_pressure_pa(16777216), 16777215);
  EXPECT_EQ(saturate_pressure_pa(std::numeric_limits<std::int32_t>::max()), 16777215);
  // pack() applies the pressure clamp itself, so a message built from an unclamped value
  // reads back as the clamped one.
  SampleMessage m = datasheet_sample();
  m.pressure_pa = -5;
  std::uint8_t payload[kSamplePayloadBytes];
  pack(m, payload);
  SampleMessage back;
  ASSERT_TRUE(unpack(payload, sizeof payload, back));
  EXPECT_EQ(back.pressure_pa, 0);
}

TEST(SampleMessage, UnpackRejectsInvalidPackedField) {
  std::uint8_t payload[kSamplePayloadBytes];
  pack(datasheet_sample(), payload);
  SampleMessage out;
  out.sample_index = 77;
  Bytes bad(payload, payload + kSamplePayloadBytes);
  bad[8] = static_cast<std::uint8_t>(bad[8] | 0x80);  // reserved bit 23
  EXPECT_FALSE(unpack(bad.data(), bad.size(), out));
  bad.assign(payload, payload + kSamplePayloadBytes);
  bad[8] = static_cast<std::uint8_t>(bad[8] | 0x60);  // method 3
  EXPECT_FALSE(unpack(bad.data(), bad.size(), out));
  bad.assign(payload, payload + kSamplePayloadBytes);
  bad[8] = static_cast<std::uint8_t>(bad[8] | 0x01);  // UP 0x15D23 >= 2^16 at oss 0
  EXPECT_FALSE(unpack(bad.data(), bad.size(), out));
  EXPECT_FALSE(unpack(payload, kSamplePayloadBytes - 1, out));
  EXPECT_EQ(out.sample_index, 77u);  // untouched
}

InfoMessage full_info() {
  InfoMessage m;
  m.sample_index = 123456;
  m.build = {1, 2, 3, 0xDEADBEEF};
  m.reset = {ResetCause::fault, 0x00001234, 0xFFFFFFF9, 0x00020000};
  const std::uint16_t words[11] = {408, 65464, 51153, 32741, 32757, 23153, 6190, 4, 32768, 56825, 2868};
  for (int i = 0; i < 11; ++i) m.calibration_words[i] = words[i];
  m.calibration_valid = true;
  m.settings.method = dsp::Method::c;
  m.settings.ma_length = 256;
  m.settings.oss = 2;
  m.settings.whitening = {-123456789, 987654321, std::numeric_limits<std::int32_t>::min()};
  m.settings.p0_pa = 99999;
  m.settings.can_node_id = 0x7F;
  m.settings.temperature_period_samples = 3000;
  m.sample_rate_hz = 50;
  m.settings_source = settings::SettingsSource::stored;
  return m;
}

TEST(InfoMessage, RoundTrip) {
  const InfoMessage m = full_info();
  EXPECT_TRUE(wire_round_trip(m, encode_info_frame, MessageType::info) == m);
  InfoMessage defaults;
  EXPECT_TRUE(wire_round_trip(defaults, encode_info_frame, MessageType::info) == defaults);
}

TEST(InfoMessage, FieldOffsetsByHand) {
  std::uint8_t payload[kInfoPayloadBytes];
  pack(full_info(), payload);
  EXPECT_EQ(payload[4], 1);
  EXPECT_EQ(payload[7], 0xEF);  // build id, little-endian
  EXPECT_EQ(payload[11], 3);    // ResetCause::fault
  EXPECT_EQ(payload[12], 0x34);
  EXPECT_EQ(payload[24], 408 & 0xFF);  // AC1 low byte
  EXPECT_EQ(payload[25], 408 >> 8);
  EXPECT_EQ(payload[44], 2868 & 0xFF);  // MD
  EXPECT_EQ(payload[46], 1);
  EXPECT_EQ(payload[47], 2);  // oss
  EXPECT_EQ(payload[48], 2);  // method C
  EXPECT_EQ(payload[49], 0x00);
  EXPECT_EQ(payload[50], 0x01);  // MA 256
  EXPECT_EQ(payload[62], 0x80);  // a1 = INT32_MIN, top byte
  EXPECT_EQ(payload[63], 99999 & 0xFF);
  EXPECT_EQ(payload[67], 50);
  EXPECT_EQ(payload[69], 3000 & 0xFF);
  EXPECT_EQ(payload[71], 0x7F);
  EXPECT_EQ(payload[72], 0);
}

TEST(InfoMessage, UnpackRejectsOutOfRangeEnumerations) {
  std::uint8_t payload[kInfoPayloadBytes];
  pack(full_info(), payload);
  for (const std::pair<int, std::uint8_t>& bad :
       {std::pair<int, std::uint8_t>{11, 7}, {46, 2}, {47, 4}, {48, 3}, {72, 2}}) {
    Bytes copy(payload, payload + kInfoPayloadBytes);
    copy[static_cast<std::size_t>(bad.first)] = bad.second;
    InfoMessage out;
    EXPECT_FALSE(unpack(copy.data(), copy.size(), out)) << bad.first;
  }
}

TEST(EventMessage, RoundTripWithDistinctCounters) {
  EventMessage m;
  m.sample_index = 0xA0B0C0D0;
  m.code = EventCode::command_rejected;
  m.detail = 0x0304;
  m.counters = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0xFFFFFFFF};
  EXPECT_TRUE(wire_round_trip(m, encode_event_frame, MessageType::event) == m);
  std::uint8_t payload[kEventPayloadBytes];
  pack(m, payload);
  EXPECT_EQ(payload[4], 12);
  EXPECT_EQ(payload[9], 1);    // bus_errors first
  EXPECT_EQ(payload[13], 2);   // retries
  EXPECT_EQ(payload[41], 9);   // frames_dropped, the 9th counter
  EXPECT_EQ(payload[53], 0xFF);
  payload[4] = kLastEventCode + 1;
  EventMessage out;
  EXPECT_FALSE(unpack(payload, sizeof payload, out));
}

TEST(ReplyMessage, RoundTripAndEcho) {
  const std::uint8_t command_payload[] = {0x03, 0x03};
  Frame command_frame;
  command_frame.type = MessageType::command;
  command_frame.sequence = 0xBEEF;
  command_frame.payload = command_payload;
  command_frame.payload_length = sizeof command_payload;
  const ReplyMessage reply = make_reply(command_frame, ReplyStatus::oss_exceeds_sample_period);
  EXPECT_EQ(reply.command_sequence, 0xBEEF);
  EXPECT_EQ(reply.command_id, 0x03);
  EXPECT_TRUE(wire_round_trip(reply, encode_reply_frame, MessageType::reply) == reply);
  std::uint8_t payload[kReplyPayloadBytes];
  pack(reply, payload);
  payload[3] = kLastReplyStatus + 1;
  ReplyMessage out;
  EXPECT_FALSE(unpack(payload, sizeof payload, out));
}

}  // namespace
}  // namespace wimu::fw::protocol
