// A CAN controller as the application sees it: classic CAN 2.0 frames, non-blocking send into
// a transmit queue (false = queue full: the caller drops and counts), non-blocking receive.
#pragma once

#include <cstdint>

namespace wimu::bsp {

struct CanFrame {
  std::uint32_t id = 0;        // 11-bit (standard) or 29-bit (extended) identifier
  bool extended = false;
  std::uint8_t dlc = 0;        // 0..8
  std::uint8_t data[8] = {};
};

struct CanErrorCounters {
  std::uint8_t transmit_errors = 0;  // TEC
  std::uint8_t receive_errors = 0;   // REC
  std::uint16_t bus_off_events = 0;
  std::uint16_t frames_dropped = 0;  // transmit queue full
};

class CanBus {
 public:
  virtual bool send(const CanFrame& frame) = 0;
  virtual bool receive(CanFrame& frame) = 0;
  [[nodiscard]] virtual CanErrorCounters counters() const = 0;

 protected:
  CanBus() = default;
  ~CanBus() = default;
  CanBus(const CanBus&) = default;
  CanBus& operator=(const CanBus&) = default;
};

}  // namespace wimu::bsp
