// The LPC1768 board as its main() sees it (target only; implemented in board.cpp). The clocks
// are already running at 100 MHz when main() starts: wimu_board_early_init() ran from
// Reset_Handler before the static constructors.
#pragma once

#include <cstdint>

#include "bsp/byte_stream.hpp"
#include "bsp/clock.hpp"
#include "bsp/i2c_bus.hpp"
#include "bsp/lpc1768/drivers/reset_cause.hpp"
#include "bsp/lpc1768/drivers/system_clock.hpp"
#include "bsp/nv_store.hpp"

namespace wimu::bsp::lpc1768 {

struct BoardRuntime {
  bsp::I2cBus& i2c;
  bsp::ByteStream& link;
  const bsp::Clock& clock;
  bsp::NvStore& settings_store;
  ResetInfo reset;
  ClockStatus clock_status;
  bool peripherals_ok;  // every driver accepted its configuration
};

// Powers and initialises the time base, the I2C bus (with bus recovery) and the UART, and
// enables their interrupts. Call once.
BoardRuntime board_start();

// Main loop helpers (application.hpp's loop): begin_iteration() before Application::run(),
// sleep_until() after it. sleep_until() returns at `deadline_us` or at any interrupt event,
// and at once when an event arrived since begin_iteration().
void board_begin_iteration();
void board_sleep_until(std::uint32_t deadline_us);

// Starts the watchdog (board::kWatchdogTimeoutUs); from then on it must be fed.
void board_watchdog_start();
void board_watchdog_feed();

void board_set_led(bool on);

}  // namespace wimu::bsp::lpc1768
