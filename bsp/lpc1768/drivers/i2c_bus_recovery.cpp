#include "bsp/lpc1768/drivers/i2c_bus_recovery.hpp"

namespace wimu::bsp::lpc1768 {

I2cRecoveryReport recover_i2c_bus(I2cBusLines& lines) {
  I2cRecoveryReport report;
  lines.to_gpio();
  lines.wait_half_clock();
  if (!lines.scl_high()) {
    lines.to_peripheral();
    report.result = I2cRecoveryResult::scl_stuck;
    return report;
  }
  while (!lines.sda_high() && report.clocks < kI2cRecoveryMaxClocks) {
    lines.drive_scl_low(true);
    lines.wait_half_clock();
    lines.drive_scl_low(false);
    lines.wait_half_clock();
    ++report.clocks;
  }
  // STOP: SDA goes low while SCL is low, then SCL rises, then SDA rises while SCL is high.
  lines.drive_scl_low(true);
  lines.wait_half_clock();
  lines.drive_sda_low(true);
  lines.wait_half_clock();
  lines.drive_scl_low(false);
  lines.wait_half_clock();
  lines.drive_sda_low(false);
  lines.wait_half_clock();
  const bool scl = lines.scl_high();
  const bool sda = lines.sda_high();
  lines.to_peripheral();
  if (!scl) {
    report.result = I2cRecoveryResult::scl_stuck;
  } else if (!sda) {
    report.result = I2cRecoveryResult::sda_stuck;
  }
  return report;
}

}  // namespace wimu::bsp::lpc1768
