#include "firmware/protocol/event_message.hpp"

#include "firmware/protocol/byte_order.hpp"

namespace wimu::fw::protocol {

namespace {
// The counters in wire order; one table so pack, unpack and == cannot disagree.
using CounterField = std::uint32_t EventCounters::*;
constexpr CounterField kCounterFields[kEventCounterCount] = {
    &EventCounters::bus_errors,     &EventCounters::retries,
    &EventCounters::late_reads,     &EventCounters::out_of_range,
    &EventCounters::stuck_events,   &EventCounters::probe_failures,
    &EventCounters::calibration_failures, &EventCounters::overruns,
    &EventCounters::frames_dropped, &EventCounters::decoder_errors,
    &EventCounters::command_errors, &EventCounters::settings_errors,
};
static_assert(sizeof(EventCounters) == kEventCounterCount * sizeof(std::uint32_t),
              "every counter must be in kCounterFields");
static_assert(9 + 4 * kEventCounterCount == kEventPayloadBytes, "event layout");
}  // namespace

bool operator==(const EventMessage& a, const EventMessage& b) {
  for (const CounterField field : kCounterFields) {
    if (a.counters.*field != b.counters.*field) {
      return false;
    }
  }
  return a.sample_index == b.sample_index && a.code == b.code && a.detail == b.detail;
}

void pack(const EventMessage& message, std::uint8_t (&payload)[kEventPayloadBytes]) {
  put_u32(&payload[0], message.sample_index);
  payload[4] = static_cast<std::uint8_t>(message.code);
  put_u32(&payload[5], message.detail);
  for (std::size_t i = 0; i < kEventCounterCount; ++i) {
    put_u32(&payload[9 + 4 * i], message.counters.*kCounterFields[i]);
  }
}

bool unpack(const std::uint8_t* payload, std::size_t length, EventMessage& out) {
  if (length != kEventPayloadBytes || payload[4] > kLastEventCode) {
    return false;
  }
  out.sample_index = get_u32(&payload[0]);
  out.code = static_cast<EventCode>(payload[4]);
  out.detail = get_u32(&payload[5]);
  for (std::size_t i = 0; i < kEventCounterCount; ++i) {
    out.counters.*kCounterFields[i] = get_u32(&payload[9 + 4 * i]);
  }
  return true;
}

std::size_t encode_event_frame(std::uint16_t sequence, const EventMessage& message,
                               std::uint8_t* out, std::size_t capacity) {
  std::uint8_t payload[kEventPayloadBytes];
  pack(message, payload);
  return encode_frame(MessageType::event, sequence, payload, kEventPayloadBytes, out, capacity);
}

}  // namespace wimu::fw::protocol
