// A test double of bsp::I2cBus with a BMP085 behind it (register level), a virtual clock, a log
// of every transfer with the virtual time it started, and error injection on chosen registers
// (after Zephyr's I2C emulators: the real driver runs unchanged against it). Optionally it
// answers `pending` for a while before completing, like the board's interrupt-driven bus.
#pragma once

#include <cstdint>
#include <vector>

#include "bsp/i2c_bus.hpp"
#include "drivers/bmp085/bmp085_calibration.hpp"

namespace wimu::drivers::test {

struct VirtualClock {
  std::uint32_t now_us = 0;
};

struct LoggedTransfer {
  std::uint32_t start_us = 0;
  std::uint8_t address7 = 0;
  std::vector<std::uint8_t> write;
  std::uint8_t read_length = 0;
  bsp::I2cStatus result = bsp::I2cStatus::ok;
  bool during_conversion = false;  // started while the chip was converting
};

// Fails the transfers whose first written byte is `reg` (and, if read_length is not 0xFF,
// whose read length matches): `skip` matching transfers pass first, then `count` fail.
struct Fault {
  std::uint8_t reg = 0;
  std::uint8_t read_length = 0xFF;  // 0xFF: any
  bsp::I2cStatus status = bsp::I2cStatus::data_nack;
  int skip = 0;
  int count = 1;                    // -1: forever
  bool hang = false;                // stay pending forever instead of failing (async only)
};

class FakeBmp085Bus final : public bsp::I2cBus {
 public:
  explicit FakeBmp085Bus(VirtualClock& clock);

  bsp::I2cStatus start(const bsp::I2cTransfer& transfer) override;
  [[nodiscard]] bsp::I2cStatus status() const override;
  void abort() override;

  // The chip.
  std::uint8_t address7 = 0x77;
  std::uint8_t chip_id = 0x55;
  std::uint16_t ut = 27898;          // next temperature result
  std::uint32_t up = 23843;          // next pressure result, already >> (8 - oss)
  std::uint8_t xlsb_low_bits = 0;    // the bits below UP that the chip also outputs
  // A chip slower than the datasheet: every conversion takes this much longer (0xF4 reads
  // SCO = 1 until it ends).
  std::uint32_t late_us = 0;
  // SCO (0xF4 bit 5) clears when a conversion ends, as the BMP180 datasheet documents. false:
  // a BMP085 whose 0xF4 reads back the command written (datasheet rev 1.3 documents only the
  // EOC pin); every start command has bit 5 set, so it reads "converting" forever.
  bool implements_sco = true;
  // As the real chip: while converting, 0xF6..0xF8 hold the PREVIOUS result (a plausible
  // stale value). false: they read 0xEE junk, which no test expects as a value.
  bool result_holds_previous = false;
  void set_calibration(const Bmp085Calibration& cal);
  void set_calibration_word(std::size_t index, std::uint16_t word);

  // The bus: 0 = completes within start(); otherwise pending for this long.
  std::uint32_t pending_us = 0;
  std::vector<Fault> faults;

  // What happened.
  std::vector<LoggedTransfer> log;
  int early_reads = 0;               // result read before the conversion had ended
  int sco_reads = 0;                 // 0xF4 read back (SCO checks)
  int aborts = 0;
  int conversions_started = 0;
  [[nodiscard]] int transfers_during_conversion() const;
  [[nodiscard]] bool converting(std::uint32_t now_us) const;

 private:
  void complete(std::uint32_t at_us) const;
  bsp::I2cStatus injected(const bsp::I2cTransfer& transfer, bool& hang);

  VirtualClock& clock_;
  std::uint8_t regs_[256] = {};
  std::vector<int> fault_seen_;
  // The running transfer.
  bsp::I2cTransfer current_{};
  mutable bsp::I2cStatus status_ = bsp::I2cStatus::ok;
  mutable bool applied_ = true;
  bsp::I2cStatus final_status_ = bsp::I2cStatus::ok;
  bool hanging_ = false;
  std::uint32_t complete_at_us_ = 0;
  // The conversion.
  mutable bool conversion_running_ = false;
  mutable std::uint32_t conversion_end_us_ = 0;
  mutable std::uint8_t conversion_cmd_ = 0;
};

}  // namespace wimu::drivers::test
