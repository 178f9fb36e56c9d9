// The WIMU application: 50 Hz scheduler, BMP085 acquisition, DSP method chain, telemetry,
// command handling and settings. A board's main() does only this:
//
//   static Application app{services};
//   app.start(clock.now_us());
//   for (;;) {
//     const std::uint32_t wake_us = app.run(clock.now_us());
//     if (app.take_watchdog_permission()) watchdog.feed();
//     sleep_until(wake_us);   // timer match at wake_us, or any interrupt (I2C, UART RX)
//   }
//
// run() never blocks: it does what is due at now_us and returns the next absolute instant at
// which it has something to do (the next 50 Hz tick or a conversion deadline). It may be
// called earlier (an interrupt woke the CPU); it then just does what is due.
#pragma once

#include <cstdint>

#include "firmware/board_services.hpp"

namespace wimu::fw {

class Application {
 public:
  explicit Application(const BoardServices& services);
  Application(const Application&) = delete;
  Application& operator=(const Application&) = delete;

  // Loads the settings, configures the sensor and the DSP, sends the first info frame and
  // starts the probe. `now_us` becomes the time of sample 0's tick.
  void start(std::uint32_t now_us);
  // Does all work due at `now_us`; returns the next instant it needs to run.
  std::uint32_t run(std::uint32_t now_us);
  // True once per produced sample since the last call: the board feeds its watchdog only then,
  // so a unit that stops producing samples is reset.
  bool take_watchdog_permission();

 private:
  // The members (driver, method chain, protocol state, settings) are the lead's to lay out;
  // boards and hostsim use only the public interface above.
  BoardServices services_;
};

}  // namespace wimu::fw
