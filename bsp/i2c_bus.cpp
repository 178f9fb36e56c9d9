#include "bsp/i2c_bus.hpp"

namespace wimu::bsp {

const char* to_string(I2cStatus status) {
  switch (status) {
    case I2cStatus::ok: return "ok";
    case I2cStatus::pending: return "pending";
    case I2cStatus::busy: return "busy";
    case I2cStatus::address_nack: return "address NACK";
    case I2cStatus::data_nack: return "data NACK";
    case I2cStatus::arbitration_lost: return "arbitration lost";
    case I2cStatus::bus_error: return "bus error";
    case I2cStatus::timeout: return "timeout";
  }
  return "unknown";
}

}  // namespace wimu::bsp
