// The PC's I2C bus: bsp::I2cBus over simulated devices, in the manner of Zephyr's I2C emulators
// (the real driver runs unchanged against a model of the chip) and ArduPilot's SITL I2C.
// Transfers complete synchronously: start() returns the final status and status() repeats it.
// Routing is by 7-bit address; an address nobody answers is an address NACK. Bus-level faults
// from a FaultPlan (stuck bus, random NACKs) are applied here; device-level ones by the device.
#pragma once

#include <array>
#include <cstdint>

#include "bsp/i2c_bus.hpp"
#include "hostsim/deterministic_rng.hpp"
#include "hostsim/fault_plan.hpp"
#include "hostsim/virtual_clock.hpp"

namespace wimu::hostsim {

class SimI2cDevice {
 public:
  virtual ~SimI2cDevice() = default;
  // Whether the device acknowledges its address now (a disappeared sensor does not).
  virtual bool acknowledges_address() { return true; }
  // One transfer addressed to the device: the write phase, then (repeated START) the read
  // phase. Returns ok, or data_nack when the device refuses a written byte.
  virtual bsp::I2cStatus on_transfer(const std::uint8_t* write_data, std::uint8_t write_length,
                                     std::uint8_t* read_data, std::uint8_t read_length) = 0;

 protected:
  SimI2cDevice() = default;
  SimI2cDevice(const SimI2cDevice&) = default;
  SimI2cDevice& operator=(const SimI2cDevice&) = default;
};

struct SimI2cBusCounters {
  std::uint32_t transfers = 0;         // start() calls
  std::uint32_t completed = 0;         // ended ok
  std::uint32_t address_nacks = 0;     // nobody at the address, or the device absent
  std::uint32_t injected_nacks = 0;    // fault plan: random NACK
  std::uint32_t stuck_timeouts = 0;    // fault plan: stuck bus
  std::uint32_t malformed = 0;         // null buffer with a non-zero length (a caller bug)
};

class SimI2cBus final : public bsp::I2cBus {
 public:
  explicit SimI2cBus(const VirtualClock& clock) : clock_(clock) {}

  // False when the address is not 7-bit or already taken. The device must outlive the bus.
  bool attach(std::uint8_t address7, SimI2cDevice& device);
  // Bus-level faults (stuck, nack) from `plan` (not owned; nullptr = none), the random NACKs
  // drawn from a stream seeded with `seed`.
  void set_faults(const FaultPlan* plan, std::uint64_t seed);

  bsp::I2cStatus start(const bsp::I2cTransfer& transfer) override;
  [[nodiscard]] bsp::I2cStatus status() const override { return status_; }
  void abort() override {}

  [[nodiscard]] const SimI2cBusCounters& counters() const { return counters_; }

 private:
  const VirtualClock& clock_;
  std::array<SimI2cDevice*, 128> devices_{};
  const FaultPlan* faults_ = nullptr;
  DeterministicRng fault_rng_{1};
  bsp::I2cStatus status_ = bsp::I2cStatus::ok;
  SimI2cBusCounters counters_{};
};

}  // namespace wimu::hostsim
