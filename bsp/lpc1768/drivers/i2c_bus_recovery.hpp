// Frees an I2C bus that a slave holds: a slave reset in the middle of a read keeps SDA low
// waiting for clocks that never come. Per the I2C specification (NXP UM10204 3.1.16) the master
// clocks SCL up to nine times until the slave lets SDA go, then sends a STOP. The I2C
// controller cannot do this itself, so the pins are switched to open-drain GPIO meanwhile.
#pragma once

#include <cstdint>

namespace wimu::bsp::lpc1768 {

// The two bus lines as open-drain GPIO ("released" = not driven, pulled high by the bus
// resistors). The board implements it with PINSEL/FIODIR; a test plays the slave.
class I2cBusLines {
 public:
  virtual void to_gpio() = 0;        // pins to GPIO, both lines released
  virtual void to_peripheral() = 0;  // pins back to the I2C controller
  virtual void drive_scl_low(bool low) = 0;
  virtual void drive_sda_low(bool low) = 0;
  [[nodiscard]] virtual bool scl_high() const = 0;
  [[nodiscard]] virtual bool sda_high() const = 0;
  virtual void wait_half_clock() = 0;  // half an SCL period of the recovery clock (5 us)

 protected:
  I2cBusLines() = default;
  ~I2cBusLines() = default;
  I2cBusLines(const I2cBusLines&) = default;
  I2cBusLines& operator=(const I2cBusLines&) = default;
};

enum class I2cRecoveryResult : std::uint8_t {
  bus_free = 0,  // both lines high afterwards
  sda_stuck,     // SDA still low after nine clocks and a STOP
  scl_stuck,     // SCL held low (a slave stretching forever, or a short): nothing to clock
};

struct I2cRecoveryReport {
  I2cRecoveryResult result = I2cRecoveryResult::bus_free;
  std::uint8_t clocks = 0;  // SCL pulses sent
};

inline constexpr std::uint8_t kI2cRecoveryMaxClocks = 9;

// Leaves the pins with the I2C controller again whatever the outcome.
I2cRecoveryReport recover_i2c_bus(I2cBusLines& lines);

}  // namespace wimu::bsp::lpc1768
