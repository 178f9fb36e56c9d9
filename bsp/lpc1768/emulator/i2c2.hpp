// I2C2 (UM10360 chapter 19, base 0x400A0000, PCONP bit 26, PCLKSEL1 bits 21:20) as a bus
// master with the devices behind it: the status-code state machine of tables 399 (master
// transmitter) and 400 (master receiver), SI and the interrupt line, STA/STO/AA, the bit rate
// from I2SCLH + I2SCLL. Each START, byte + acknowledge and STOP takes its number of SCL periods
// (1, 9, 1) of emulated time; the status code appears, with SI, when it is over.
//
// The devices are hostsim SimI2cDevice objects (the register-level BMP085): the bytes of a
// write phase reach the device at the repeated START or STOP that ends it; read bytes are
// fetched from it one at a time as the master clocks them. Bus faults from a hostsim
// FaultPlan: `nack` (one draw per transfer, as hostsim's bus does: the address is not
// acknowledged), `stuck` (SDA held low: no START completes and the GPIO side reads SDA low).
// Not modelled: slave mode, arbitration with another master, clock stretching, bus errors
// from glitches, any electrical effect (rise times, pull-up strength).
// Failures: the controller used while unpowered (board.cpp), SDA2/SCL2 not routed to
// P0.10/P0.11 or not open drain, I2SCLH or I2SCLL below 4 (19.8.5), SCL faster than 400 kHz
// (19.1), I2DAT written while SI is 0, an action the state machine does not allow.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "bsp/lpc1768/emulator/peripheral.hpp"
#include "hostsim/deterministic_rng.hpp"
#include "hostsim/fault_plan.hpp"
#include "hostsim/sim_i2c_bus.hpp"
#include "hostsim/virtual_clock.hpp"

namespace wimu::lpc1768emu {

class GpioPorts;
class PinConnect;

struct I2cCounters {
  std::uint32_t starts = 0;
  std::uint32_t address_nacks = 0;
  std::uint32_t injected_nacks = 0;
  std::uint32_t bytes_written = 0;
  std::uint32_t bytes_read = 0;
  std::uint32_t stops = 0;
};

class I2c2 final : public Peripheral {
 public:
  static constexpr std::uint32_t kBase = 0x400A0000u;
  static constexpr std::uint32_t kPconpBit = 1u << 26;
  static constexpr int kIrq = 12;

  // `device_clock` is the hostsim clock the devices read; the board keeps it at emulated time.
  I2c2(ChipContext& chip, const PinConnect& pins, GpioPorts& gpio,
       hostsim::VirtualClock& device_clock);

  [[nodiscard]] const char* name() const override { return "I2C2"; }
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  void reset() override;
  [[nodiscard]] Picoseconds next_event_ps() const override { return action_done_ps_; }
  void advance_to(Picoseconds now_ps) override;
  [[nodiscard]] bool irq_asserted() const override { return enabled() && si_; }

  void attach(std::uint8_t address7, hostsim::SimI2cDevice& device);
  void set_faults(const hostsim::FaultPlan* plan, std::uint64_t seed);
  [[nodiscard]] const I2cCounters& counters() const { return counters_; }

 private:
  enum class Action : std::uint8_t { none, start, address, write_byte, read_byte, stop };
  enum class Phase : std::uint8_t { idle, started, transmitting, receiving };

  [[nodiscard]] bool enabled() const { return (con_ & kEn) != 0; }
  [[nodiscard]] bool bus_stuck() const;
  [[nodiscard]] Picoseconds scl_period_ps() const;
  void proceed(std::uint32_t address);
  void schedule(Action action, std::uint32_t scl_periods);
  void complete(Action action);
  void commit_writes();
  void sync_device_clock();

  static constexpr std::uint32_t kAa = 1u << 2;
  static constexpr std::uint32_t kSi = 1u << 3;
  static constexpr std::uint32_t kSto = 1u << 4;
  static constexpr std::uint32_t kSta = 1u << 5;
  static constexpr std::uint32_t kEn = 1u << 6;

  ChipContext& chip_;
  const PinConnect& pins_;
  GpioPorts& gpio_;
  hostsim::VirtualClock& device_clock_;
  std::array<hostsim::SimI2cDevice*, 128> devices_{};
  const hostsim::FaultPlan* faults_ = nullptr;
  hostsim::DeterministicRng fault_rng_{1};

  std::uint32_t con_ = 0;  // AA, STA, STO, I2EN (SI kept in si_)
  bool si_ = false;
  std::uint32_t stat_ = 0xF8;
  std::uint32_t dat_ = 0;
  std::uint32_t adr_[4] = {};
  std::uint32_t mask_[4] = {};
  std::uint32_t sclh_ = 4;
  std::uint32_t scll_ = 4;
  std::uint32_t mmctrl_ = 0;
  Phase phase_ = Phase::idle;
  Action action_ = Action::none;
  Picoseconds action_done_ps_ = kNever;
  hostsim::SimI2cDevice* target_ = nullptr;  // the addressed device that acknowledged
  bool reading_ = false;
  bool nacked_this_transfer_ = false;
  std::vector<std::uint8_t> write_phase_;
  I2cCounters counters_{};
};

}  // namespace wimu::lpc1768emu
