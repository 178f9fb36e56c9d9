// The "no lost wake-up" rule of the main loop. Interrupt handlers that produce work for the
// application (I2C transfer ended, UART byte received, timer match) call signal(); the loop
// calls begin_iteration() before running the application, and the board's sleep checks
// may_sleep() with interrupts masked, then executes WFI still masked (a pending interrupt
// wakes WFI even while PRIMASK is set) and unmasks, so the handler runs after the wake-up. An
// event that arrives while the application runs, or between its return and the masking,
// sets the flag and the CPU does not sleep.
#pragma once

#include <cstdint>

#include "bsp/lpc1768/drivers/microsecond_timer.hpp"

namespace wimu::bsp::lpc1768 {

class WakeGate {
 public:
  void signal() { pending_ = true; }
  void begin_iteration() { pending_ = false; }
  // Call with interrupts masked.
  [[nodiscard]] bool may_sleep(std::uint32_t now_us, std::uint32_t deadline_us,
                               std::uint32_t min_lead_us) const {
    return !pending_ && worth_sleeping(now_us, deadline_us, min_lead_us);
  }

 private:
  volatile bool pending_ = false;
};

}  // namespace wimu::bsp::lpc1768
