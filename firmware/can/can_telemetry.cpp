#include "firmware/can/can_telemetry.hpp"

namespace wimu::fw::can {

CanTelemetry::CanTelemetry(bsp::CanBus& bus, std::uint8_t node_id)
    : bus_(bus), node_id_(valid_node_id(node_id) ? node_id : kDefaultNodeId) {}

bool CanTelemetry::set_node_id(std::uint8_t node_id) {
  if (!valid_node_id(node_id)) return false;
  node_id_ = node_id;
  return true;
}

bool CanTelemetry::queue(const bsp::CanFrame& frame) {
  if (bus_.send(frame)) return true;
  ++counters_.frames_dropped;
  return false;
}

bool CanTelemetry::publish_sample(const CanSample& sample) {
  bsp::CanFrame frames[kFramesPerSample];
  if (!pack_sample(sample, node_id_, frames)) {
    ++counters_.rejected;
    return false;
  }
  bool all = true;
  // Every frame is offered even after a refusal: the queue may have room again for the next
  // (the driver frees hardware buffers as it goes), and the receiver discards an incomplete
  // sample whole.
  for (const bsp::CanFrame& frame : frames) all = queue(frame) && all;
  if (all) ++counters_.samples_sent;
  return all;
}

bool CanTelemetry::publish_status(std::uint16_t link_frames_dropped) {
  const bsp::CanErrorCounters bus = bus_.counters();
  CanStatus status;
  status.transmit_errors = bus.transmit_errors;
  status.receive_errors = bus.receive_errors;
  status.bus_off_events = bus.bus_off_events;
  status.can_frames_dropped = bus.frames_dropped;
  status.link_frames_dropped = link_frames_dropped;
  bsp::CanFrame frame;
  if (!pack_status(status, node_id_, frame)) return false;
  return queue(frame);
}

bool CanTelemetry::publish_info(const CanInfo& info) {
  bsp::CanFrame frame;
  if (!pack_info(info, node_id_, frame)) {
    ++counters_.rejected;
    return false;
  }
  return queue(frame);
}

}  // namespace wimu::fw::can
