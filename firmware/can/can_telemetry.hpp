// The unit's CAN output: packs samples, status and info into frames and queues them on a
// bsp::CanBus. Never blocks: a frame the transmit queue refuses is dropped and counted (the
// driver counts it too, and the status message reports it). The application owns one of these
// when BoardServices::can is set:
//
//   fw::can::CanTelemetry can_out{*services.can, settings.can_node_id};
//   can_out.publish_info(info);            // at start, after settings change, once a second
//   can_out.publish_sample(sample);        // every sample
//   can_out.publish_status(link_dropped);  // once a second
#pragma once

#include <cstdint>

#include "bsp/can_bus.hpp"
#include "firmware/can/can_codec.hpp"

namespace wimu::fw::can {

class CanTelemetry {
 public:
  struct Counters {
    std::uint32_t samples_sent = 0;      // all three frames accepted by the queue
    std::uint32_t rejected = 0;  // oss, method or reset cause out of range: nothing sent
    std::uint32_t frames_dropped = 0;    // refused by the transmit queue
  };

  // An invalid node id falls back to kDefaultNodeId (and node_id_valid() says so).
  explicit CanTelemetry(bsp::CanBus& bus, std::uint8_t node_id = kDefaultNodeId);
  CanTelemetry(const CanTelemetry&) = delete;
  CanTelemetry& operator=(const CanTelemetry&) = delete;

  // False (node id unchanged) when `node_id` is outside 1..127.
  bool set_node_id(std::uint8_t node_id);
  [[nodiscard]] std::uint8_t node_id() const { return node_id_; }

  // True when every frame was queued.
  bool publish_sample(const CanSample& sample);
  // Reports the bus's own counters plus the UART's dropped frames.
  bool publish_status(std::uint16_t link_frames_dropped);
  bool publish_info(const CanInfo& info);

  [[nodiscard]] const Counters& counters() const { return counters_; }

 private:
  bool queue(const bsp::CanFrame& frame);

  bsp::CanBus& bus_;
  std::uint8_t node_id_;
  Counters counters_{};
};

}  // namespace wimu::fw::can
