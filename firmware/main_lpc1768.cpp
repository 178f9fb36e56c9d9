// LPC1768 main.
//
// With the application library (WIMU_LPC1768_WITH_APP, set by firmware/boards/lpc1768.cmake
// when the target wimu_app exists) it is the loop of firmware/application.hpp: run what is
// due, feed the watchdog only when a sample was produced, sleep until the next deadline or
// interrupt.
//
// Without it, the image is the board bring-up firmware: every 250 ms it toggles the LED, reads
// the BMP085's chip id (register 0xD0, 0x55) over I2C and sends one status line over the
// Bluetooth UART, feeding the watchdog each time a transfer ends.
#include <cstddef>
#include <cstdint>

#include "bsp/clock.hpp"
#include "bsp/lpc1768/board_runtime.hpp"

#ifndef WIMU_BUILD_ID
#define WIMU_BUILD_ID 0u
#endif
#ifndef WIMU_VERSION_MAJOR
#define WIMU_VERSION_MAJOR 0
#define WIMU_VERSION_MINOR 0
#define WIMU_VERSION_PATCH 0
#endif

namespace lpc = wimu::bsp::lpc1768;

#ifdef WIMU_LPC1768_WITH_APP
#include "firmware/application.hpp"
#include "firmware/board_services.hpp"

namespace {

wimu::fw::ResetCause to_cause(lpc::ResetSource source) {
  switch (source) {
    case lpc::ResetSource::power_on: return wimu::fw::ResetCause::power_on;
    case lpc::ResetSource::external: return wimu::fw::ResetCause::external;
    case lpc::ResetSource::watchdog: return wimu::fw::ResetCause::watchdog;
    case lpc::ResetSource::fault: return wimu::fw::ResetCause::fault;
    case lpc::ResetSource::brown_out: return wimu::fw::ResetCause::brown_out;
    case lpc::ResetSource::software: return wimu::fw::ResetCause::software;
  }
  return wimu::fw::ResetCause::unknown;
}

}  // namespace

int main() {
  const lpc::BoardRuntime board = lpc::board_start();
  wimu::fw::BoardServices services{board.i2c, board.link, board.clock, board.settings_store};
  services.reset.cause = to_cause(board.reset.source);
  services.reset.fault_pc = board.reset.fault_pc;
  services.reset.fault_lr = board.reset.fault_lr;
  services.reset.fault_cfsr = board.reset.fault_cfsr;
  services.build.version_major = WIMU_VERSION_MAJOR;
  services.build.version_minor = WIMU_VERSION_MINOR;
  services.build.version_patch = WIMU_VERSION_PATCH;
  services.build.build_id = WIMU_BUILD_ID;

  static wimu::fw::Application app{services};
  app.start(board.clock.now_us());
  lpc::board_watchdog_start();
  for (;;) {
    lpc::board_begin_iteration();
    const std::uint32_t wake_us = app.run(board.clock.now_us());
    if (app.take_watchdog_permission()) lpc::board_watchdog_feed();
    lpc::board_sleep_until(wake_us);
  }
}

#else  // bring-up firmware

namespace {

constexpr std::uint8_t kBmp085Address = 0x77;
constexpr std::uint8_t kBmp085ChipIdRegister = 0xD0;
constexpr std::uint32_t kReportPeriodUs = 250'000;  // < the 500 ms watchdog time-out

class Line {
 public:
  void text(const char* s) {
    while (*s != '\0' && length_ < sizeof(buffer_)) buffer_[length_++] = static_cast<std::uint8_t>(*s++);
  }
  void hex(std::uint32_t value, int digits) {
    for (int i = digits - 1; i >= 0; --i) {
      const auto nibble = static_cast<std::uint8_t>((value >> (4 * i)) & 0xFu);
      if (length_ < sizeof(buffer_)) {
        buffer_[length_++] = static_cast<std::uint8_t>(nibble < 10 ? '0' + nibble : 'a' + nibble - 10);
      }
    }
  }
  void send(wimu::bsp::ByteStream& link) {
    if (link.write_space() >= length_) (void)link.write(buffer_, length_);  // else dropped
    length_ = 0;
  }

 private:
  std::uint8_t buffer_[96] = {};
  std::size_t length_ = 0;
};

const char* reset_name(lpc::ResetSource source) {
  switch (source) {
    case lpc::ResetSource::power_on: return "power-on";
    case lpc::ResetSource::external: return "pin";
    case lpc::ResetSource::watchdog: return "watchdog";
    case lpc::ResetSource::fault: return "fault";
    case lpc::ResetSource::brown_out: return "brown-out";
    case lpc::ResetSource::software: return "software";
  }
  return "?";
}

}  // namespace

int main() {
  const lpc::BoardRuntime board = lpc::board_start();
  Line line;
  line.text("wimu-lpc1768 bring-up build ");
  line.hex(WIMU_BUILD_ID, 8);
  line.text(" reset=");
  line.text(reset_name(board.reset.source));
  if (board.reset.source == lpc::ResetSource::fault) {
    line.text(" pc=");
    line.hex(board.reset.fault_pc, 8);
    line.text(" lr=");
    line.hex(board.reset.fault_lr, 8);
    line.text(" cfsr=");
    line.hex(board.reset.fault_cfsr, 8);
  }
  line.text(board.clock_status == lpc::ClockStatus::running_on_pll ? " clock=pll" : " clock=FAIL");
  line.text(board.peripherals_ok ? "\r\n" : " peripherals=FAIL\r\n");
  line.send(board.link);

  lpc::board_watchdog_start();
  std::uint32_t next_us = board.clock.now_us() + kReportPeriodUs;
  std::uint8_t chip_id = 0;
  bool led = false;
  bool transfer_running = false;
  for (;;) {
    lpc::board_begin_iteration();
    const std::uint32_t now = board.clock.now_us();
    if (transfer_running && board.i2c.status() != wimu::bsp::I2cStatus::pending) {
      transfer_running = false;
      const wimu::bsp::I2cStatus result = board.i2c.status();
      line.text("bmp085 ");
      line.text(wimu::bsp::to_string(result));
      line.text(" id=");
      line.hex(chip_id, 2);
      line.text("\r\n");
      line.send(board.link);
      // Fed once a transfer ends, whatever its result: the loop and the bus driver are alive.
      lpc::board_watchdog_feed();
    }
    if (wimu::bsp::time_reached(now, next_us)) {
      next_us += kReportPeriodUs;  // absolute schedule: no drift
      led = !led;
      lpc::board_set_led(led);
      static const std::uint8_t reg = kBmp085ChipIdRegister;
      wimu::bsp::I2cTransfer t;
      t.address7 = kBmp085Address;
      t.write_data = &reg;
      t.write_length = 1;
      t.read_data = &chip_id;
      t.read_length = 1;
      transfer_running = board.i2c.start(t) == wimu::bsp::I2cStatus::pending;
    }
    std::uint8_t rx[16];
    (void)board.link.read(rx, sizeof(rx));  // commands are the application's; drained here
    // While a transfer runs, wake at its deadline at the latest (status() notices a timeout).
    lpc::board_sleep_until(transfer_running ? now + 2'000u : next_us);
  }
}

#endif
