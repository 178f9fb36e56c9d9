// The I2C master the board offers to drivers. One transfer at a time: an optional write phase,
// then (after a repeated START) an optional read phase, to a 7-bit address.
//
// Transfers may complete asynchronously (the LPC1768 runs them from its I2C interrupt), so the
// interface is start-then-poll: start() returns at once and status() reports `pending` until
// the transfer has ended. A driver never waits in a loop for it; the scheduler calls the driver
// again on the next event. Implementations that finish synchronously (the PC's simulated bus)
// simply return the final status from start().
#pragma once

#include <cstdint>

namespace wimu::bsp {

enum class I2cStatus : std::uint8_t {
  ok = 0,            // transfer complete, every byte acknowledged
  pending,           // transfer still running
  busy,              // start() refused: another transfer is running
  address_nack,      // no device acknowledged SLA+W or SLA+R
  data_nack,         // the device refused a data byte of the write phase
  arbitration_lost,  // another master (or a glitch) won the bus
  bus_error,         // illegal START/STOP seen, or a stuck bus that recovery could not free
  timeout,           // the transfer did not end within the bus implementation's time limit
};

[[nodiscard]] constexpr bool is_error(I2cStatus status) {
  return status != I2cStatus::ok && status != I2cStatus::pending && status != I2cStatus::busy;
}

[[nodiscard]] const char* to_string(I2cStatus status);

struct I2cTransfer {
  std::uint8_t address7 = 0;
  const std::uint8_t* write_data = nullptr;  // must stay valid until the transfer ends
  std::uint8_t write_length = 0;
  std::uint8_t* read_data = nullptr;         // must stay valid until the transfer ends
  std::uint8_t read_length = 0;
};

class I2cBus {
 public:
  // Starts `transfer`. Returns `pending` when it runs in the background, `busy` when a transfer
  // is already running (nothing is started), or the final status when it completed at once.
  virtual I2cStatus start(const I2cTransfer& transfer) = 0;
  // The status of the transfer last started: `pending` while it runs, then its final result.
  [[nodiscard]] virtual I2cStatus status() const = 0;
  // Abandons a running transfer (a STOP is sent, the bus is freed). No-op when idle.
  virtual void abort() = 0;

 protected:
  I2cBus() = default;
  ~I2cBus() = default;
  I2cBus(const I2cBus&) = default;
  I2cBus& operator=(const I2cBus&) = default;
};

}  // namespace wimu::bsp
