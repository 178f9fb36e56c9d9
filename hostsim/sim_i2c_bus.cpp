#include "hostsim/sim_i2c_bus.hpp"

namespace wimu::hostsim {

bool SimI2cBus::attach(std::uint8_t address7, SimI2cDevice& device) {
  if (address7 > 0x7F || devices_[address7] != nullptr) return false;
  devices_[address7] = &device;
  return true;
}

void SimI2cBus::set_faults(const FaultPlan* plan, std::uint64_t seed) {
  faults_ = plan;
  fault_rng_ = DeterministicRng(seed);
}

bsp::I2cStatus SimI2cBus::start(const bsp::I2cTransfer& transfer) {
  ++counters_.transfers;
  const double t_s = clock_.now_s();
  auto finish = [this](bsp::I2cStatus s) {
    status_ = s;
    if (s == bsp::I2cStatus::ok) ++counters_.completed;
    return s;
  };
  if ((transfer.write_length > 0 && transfer.write_data == nullptr) ||
      (transfer.read_length > 0 && transfer.read_data == nullptr)) {
    ++counters_.malformed;
    return finish(bsp::I2cStatus::bus_error);
  }
  if (faults_ != nullptr) {
    // One draw per transfer whenever NACKs are planned, so the stream does not depend on
    // which windows are open.
    const bool nacked = !faults_->nacks.empty() &&
                        fault_rng_.bernoulli(faults_->nack_probability(t_s));
    if (faults_->stuck_at(t_s)) {
      ++counters_.stuck_timeouts;
      return finish(bsp::I2cStatus::timeout);
    }
    if (nacked) {
      ++counters_.injected_nacks;
      return finish(bsp::I2cStatus::address_nack);
    }
  }
  SimI2cDevice* device = transfer.address7 <= 0x7F ? devices_[transfer.address7] : nullptr;
  if (device == nullptr || !device->acknowledges_address()) {
    ++counters_.address_nacks;
    return finish(bsp::I2cStatus::address_nack);
  }
  return finish(device->on_transfer(transfer.write_data, transfer.write_length,
                                    transfer.read_data, transfer.read_length));
}

}  // namespace wimu::hostsim
