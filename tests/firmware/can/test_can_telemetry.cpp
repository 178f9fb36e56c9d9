#include <gtest/gtest.h>

#include <vector>

#include "firmware/can/can_telemetry.hpp"

namespace wimu::fw::can {
namespace {

// A bus whose queue takes `room` more frames; counts refusals like a driver does.
class FakeBus final : public bsp::CanBus {
 public:
  bool send(const bsp::CanFrame& frame) override {
    if (room == 0) {
      ++counters_.frames_dropped;
      return false;
    }
    --room;
    sent.push_back(frame);
    return true;
  }
  bool receive(bsp::CanFrame&) override { return false; }
  [[nodiscard]] bsp::CanErrorCounters counters() const override { return counters_; }

  std::size_t room = 1000;
  std::vector<bsp::CanFrame> sent;
  bsp::CanErrorCounters counters_{};
};

CanSample a_sample() {
  CanSample s;
  s.sample_index = 77;
  s.relative_q16_m = 65536;
  s.altitude_q16_m = 65536 * 250;
  s.pressure_pa = 98000;
  s.temperature_dc = 230;
  s.oss = 0;
  s.method = dsp::Method::a;
  return s;
}

TEST(CanTelemetry, SampleGoesOutAsThreeFramesOfTheNode) {
  FakeBus bus;
  CanTelemetry tx{bus};
  EXPECT_EQ(tx.node_id(), kDefaultNodeId);
  ASSERT_TRUE(tx.publish_sample(a_sample()));
  ASSERT_EQ(bus.sent.size(), 3u);
  EXPECT_EQ(bus.sent[0].id, 0x190u);
  EXPECT_EQ(bus.sent[1].id, 0x290u);
  EXPECT_EQ(bus.sent[2].id, 0x390u);
  EXPECT_EQ(tx.counters().samples_sent, 1u);

  EXPECT_FALSE(tx.set_node_id(0));
  EXPECT_FALSE(tx.set_node_id(200));
  EXPECT_EQ(tx.node_id(), kDefaultNodeId);
  ASSERT_TRUE(tx.set_node_id(0x05));
  ASSERT_TRUE(tx.publish_sample(a_sample()));
  EXPECT_EQ(bus.sent[3].id, 0x185u);
}

TEST(CanTelemetry, InvalidConstructorNodeFallsBackToDefault) {
  FakeBus bus;
  CanTelemetry tx{bus, 0};
  EXPECT_EQ(tx.node_id(), kDefaultNodeId);
}

TEST(CanTelemetry, AFullQueueDropsAndCountsWithoutBlocking) {
  FakeBus bus;
  bus.room = 2;
  CanTelemetry tx{bus};
  EXPECT_FALSE(tx.publish_sample(a_sample()));
  EXPECT_EQ(bus.sent.size(), 2u);
  EXPECT_EQ(tx.counters().frames_dropped, 1u);
  EXPECT_EQ(tx.counters().samples_sent, 0u);
  EXPECT_FALSE(tx.publish_sample(a_sample()));
  EXPECT_EQ(tx.counters().frames_dropped, 4u);
}

TEST(CanTelemetry, BadSampleIsRejectedAndNothingSent) {
  FakeBus bus;
  CanTelemetry tx{bus};
  CanSample s = a_sample();
  s.oss = 9;
  EXPECT_FALSE(tx.publish_sample(s));
  EXPECT_TRUE(bus.sent.empty());
  EXPECT_EQ(tx.counters().rejected, 1u);
}

TEST(CanTelemetry, StatusCarriesTheBusCounters) {
  FakeBus bus;
  bus.counters_.transmit_errors = 9;
  bus.counters_.receive_errors = 3;
  bus.counters_.bus_off_events = 2;
  bus.counters_.frames_dropped = 300;
  CanTelemetry tx{bus};
  ASSERT_TRUE(tx.publish_status(17));
  ASSERT_EQ(bus.sent.size(), 1u);
  CanDecoded d;
  ASSERT_EQ(decode_frame(bus.sent[0], d), DecodeResult::ok);
  EXPECT_EQ(d.message, CanMessage::status);
  EXPECT_EQ(d.status.transmit_errors, 9);
  EXPECT_EQ(d.status.receive_errors, 3);
  EXPECT_EQ(d.status.bus_off_events, 2);
  EXPECT_EQ(d.status.can_frames_dropped, 300);
  EXPECT_EQ(d.status.link_frames_dropped, 17);

  CanInfo info;
  info.build.build_id = 0x1234abcdu;
  ASSERT_TRUE(tx.publish_info(info));
  ASSERT_EQ(decode_frame(bus.sent[1], d), DecodeResult::ok);
  EXPECT_EQ(d.message, CanMessage::info);
  EXPECT_EQ(d.info, info);
}

}  // namespace
}  // namespace wimu::fw::can
