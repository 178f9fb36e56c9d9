#include <gtest/gtest.h>

#include <vector>

#include "firmware/can/can_sample_assembler.hpp"

namespace wimu::fw::can {
namespace {

CanSample sample_at(std::uint32_t index) {
  CanSample s;
  s.sample_index = index;
  s.relative_q16_m = static_cast<std::int32_t>(index * 7u) - 1000;
  s.altitude_q16_m = static_cast<std::int32_t>(index * 13u) + 65536 * 100;
  s.pressure_pa = 100000 + static_cast<std::int32_t>(index % 1000u);
  s.temperature_dc = 215;
  s.flags = static_cast<std::uint16_t>(index & 0x3u);
  s.oss = 1;
  s.method = dsp::Method::b;
  return s;
}

std::vector<CanDecoded> decoded_frames(const CanSample& s, std::uint8_t node = kDefaultNodeId) {
  bsp::CanFrame frames[kFramesPerSample];
  EXPECT_TRUE(pack_sample(s, node, frames));
  std::vector<CanDecoded> out;
  for (const auto& f : frames) {
    CanDecoded d;
    EXPECT_EQ(decode_frame(f, d), DecodeResult::ok);
    out.push_back(d);
  }
  return out;
}

TEST(CanSampleAssembler, InOrderFramesGiveEverySample) {
  CanSampleAssembler a;
  std::vector<CanSample> got;
  for (std::uint32_t i = 0; i < 600; ++i) {  // crosses the seq wrap twice
    for (const auto& d : decoded_frames(sample_at(i))) {
      CanSample s;
      if (a.push(d, s)) got.push_back(s);
    }
  }
  ASSERT_EQ(got.size(), 600u);
  for (std::uint32_t i = 0; i < 600; ++i) EXPECT_EQ(got[i], sample_at(i));
  EXPECT_EQ(a.counters().incomplete, 0u);
  EXPECT_EQ(a.flush(), 0u);
}

TEST(CanSampleAssembler, InterleavedSamplesStillJoinCorrectly) {
  // Identifier priority on a busy bus sends all 0x190 frames before the 0x290s and 0x390s.
  CanSampleAssembler a;
  std::vector<std::vector<CanDecoded>> parts;
  for (std::uint32_t i = 10; i < 13; ++i) parts.push_back(decoded_frames(sample_at(i)));
  std::vector<CanSample> got;
  for (std::size_t k = 0; k < 3; ++k) {
    for (const auto& p : parts) {
      CanSample s;
      if (a.push(p[k], s)) got.push_back(s);
    }
  }
  ASSERT_EQ(got.size(), 3u);
  for (std::uint32_t i = 0; i < 3; ++i) EXPECT_EQ(got[i], sample_at(10 + i));
}

TEST(CanSampleAssembler, ALostFrameDiscardsOnlyThatSample) {
  CanSampleAssembler a;
  std::vector<CanSample> got;
  for (std::uint32_t i = 0; i < 20; ++i) {
    auto frames = decoded_frames(sample_at(i));
    if (i == 5) frames.erase(frames.begin() + 1);  // sample 5 loses its absolute frame
    for (const auto& d : frames) {
      CanSample s;
      if (a.push(d, s)) got.push_back(s);
    }
  }
  ASSERT_EQ(got.size(), 19u);
  for (const auto& s : got) {
    EXPECT_NE(s.sample_index, 5u);
    EXPECT_EQ(s, sample_at(s.sample_index));
  }
  // Sample 5's two parts are evicted as samples 6.. come in, or found at flush.
  EXPECT_EQ(a.counters().incomplete + a.flush(), 1u);
}

TEST(CanSampleAssembler, SameSeq256LaterNeverMixesTwoSamples) {
  CanSampleAssembler a;
  auto first = decoded_frames(sample_at(3));
  auto later = decoded_frames(sample_at(3 + 256));
  CanSample s;
  EXPECT_FALSE(a.push(first[0], s));
  EXPECT_FALSE(a.push(first[1], s));
  // sample 3's time frame is lost; sample 259 arrives with the same seq
  EXPECT_FALSE(a.push(later[0], s));
  EXPECT_FALSE(a.push(later[1], s));
  ASSERT_TRUE(a.push(later[2], s));
  EXPECT_EQ(s, sample_at(259));
  EXPECT_EQ(a.counters().duplicates, 1u);
  EXPECT_EQ(a.counters().incomplete, 1u);
}

TEST(CanSampleAssembler, TwoNodesAreKeptApart) {
  CanSampleAssembler a;
  auto n1 = decoded_frames(sample_at(1), 0x10);
  CanSample other = sample_at(1);
  other.relative_q16_m = 42;
  auto n2 = decoded_frames(other, 0x11);
  std::vector<CanSample> got;
  for (std::size_t k = 0; k < 3; ++k) {
    CanSample s;
    if (a.push(n1[k], s)) got.push_back(s);
    if (a.push(n2[k], s)) got.push_back(s);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], sample_at(1));
  EXPECT_EQ(got[1], other);
}

TEST(CanSampleAssembler, StatusAndInfoAreNotSamples) {
  CanSampleAssembler a;
  CanDecoded d;
  d.message = CanMessage::status;
  CanSample s;
  EXPECT_FALSE(a.push(d, s));
  d.message = CanMessage::info;
  EXPECT_FALSE(a.push(d, s));
  EXPECT_EQ(a.flush(), 0u);
}

}  // namespace
}  // namespace wimu::fw::can
