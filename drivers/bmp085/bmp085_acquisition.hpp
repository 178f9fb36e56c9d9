// The BMP085 acquisition state machine. The scheduler drives it; it never sleeps or
// busy-waits. Per sample (one call of start_sample() per 50 Hz tick):
//
//   [temperature due] write 0xF4=0x2E -> wait 4.5 ms + margin -> read 0xF4 (SCO)
//                     -> read 0xF6..0xF7 (UT)
//   write 0xF4=0x34+(oss<<6) -> wait conversion(oss) + margin -> read 0xF4 (SCO)
//                     -> read 0xF6..0xF8 (UP)
//
// "wait" is a deadline: poll() returns at once and next_event_us() says when to call again.
// No transfer is made to the chip while it converts. At the deadline (the datasheet's maximum
// conversion time + margin) the chip is done by its datasheet, and the result is read. The
// one-byte read of 0xF4 before it is a check for a chip slower than the datasheet, which still
// holds the PREVIOUS result in 0xF6..0xF8, a plausible wrong value. It relies on SCO (0xF4 bit
// 5, 1 while a conversion runs), which the BMP180 datasheet documents and the BMP085 datasheet
// (rev 1.3) does not: a BMP085 may read back the command written (bit 5 set) forever. So SCO
// is believed only once the chip has shown it implements it (a read of 0xF4 with bit 5 clear
// at the end of a conversion; learned again at every begin()); until then the result is read
// at the deadline whatever bit 5 says (counted in sco_unconfirmed). A chip that has shown SCO
// and reads SCO = 1 at the deadline: the sample is flagged kLate, the chip is left alone for
// kLateRecheckUs, and SCO is read again; a conversion that ends in time is delivered (kLate);
// one that has not ended when the rest of the sample would no longer fit the period, or after
// kMaxLateRechecks re-checks, ends the sample with kLate | kBusError (no data), never with the
// stale result. An end_of_conversion() signal (the EOC pin, where the board wires it) replaces
// the SCO read and ends the wait early. Start-up (begin()) probes the chip id, optionally
// soft-resets, and reads the calibration, with bounded retries, the same way.
#pragma once

#include <cstdint>

#include "bsp/i2c_bus.hpp"
#include "drivers/bmp085/bmp085_calibration.hpp"
#include "drivers/bmp085/bmp085_compensation.hpp"

namespace wimu::drivers {

struct Bmp085Config {
  std::uint8_t oss = 0;                      // 0..3
  std::uint16_t temperature_every_n = 50;    // a temperature conversion every N samples (1 s)
  std::uint32_t sample_period_us = 20000;    // 50 Hz
  std::uint32_t conversion_margin_us = 500;  // added to the datasheet's maximum conversion time
  std::uint8_t max_retries = 2;              // per transfer, after the first attempt
  std::uint16_t stuck_after_samples = 50;    // identical UP this many times -> `stuck` (0: off)
  bool soft_reset_on_begin = false;
};

enum class Bmp085ConfigStatus : std::uint8_t {
  ok = 0,
  oss_out_of_range,
  conversions_exceed_period,  // e.g. oss 3 at 50 Hz: 25.5 ms > 20 ms
  temperature_period_zero,
};
[[nodiscard]] const char* to_string(Bmp085ConfigStatus status);
[[nodiscard]] Bmp085ConfigStatus check_config(const Bmp085Config& config);

// Health bits reported with every sample (the telemetry carries them in its flags).
namespace bmp085_health {
inline constexpr std::uint16_t kBusError = 1u << 0;           // a transfer failed after retries
inline constexpr std::uint16_t kRetried = 1u << 1;            // a transfer needed a retry
inline constexpr std::uint16_t kNotReady = 1u << 2;           // not probed/calibrated (no data)
inline constexpr std::uint16_t kCalibrationInvalid = 1u << 3; // calibration read was rejected
inline constexpr std::uint16_t kOutOfRange = 1u << 4;         // outside 300..1100 hPa / -40..85 C
inline constexpr std::uint16_t kStuck = 1u << 5;              // UP unchanged for N samples
// kLate: a result was read late: the scheduler polled more than one margin after the
// deadline, or the chip was still converting at the deadline (SCO = 1). Alone, the value is
// valid (a late but finished conversion). kLate | kBusError: the conversion did not finish in
// time and the sample was given up (no data; the stale result registers were not used).
inline constexpr std::uint16_t kLate = 1u << 6;
inline constexpr std::uint16_t kCompensationError = 1u << 7;  // the maths refused (divisor 0)
inline constexpr std::uint16_t kWrongChipId = 1u << 8;        // chip id != 0x55
inline constexpr std::uint16_t kOverrun = 1u << 9;            // a tick came before the last sample ended
// Any of these means the sample carries no valid pressure.
inline constexpr std::uint16_t kNoData = kBusError | kNotReady | kCalibrationInvalid |
                                         kCompensationError | kWrongChipId | kOverrun;
}  // namespace bmp085_health

// What the reading fields of a sample hold when (health & kNoData) != 0: never a plausible
// temperature or pressure.
inline constexpr std::int32_t kInvalidReading = INT32_MIN;

struct Bmp085Sample {
  std::uint32_t tag = 0;             // the caller's label given to start_sample() (a sample index)
  std::uint16_t ut = 0;              // raw temperature in force for this sample
  std::uint32_t up = 0;              // raw pressure, already >> (8 - oss)
  std::uint8_t oss = 0;
  bool temperature_fresh = false;    // UT was read during this sample
  Bmp085Reading reading{};           // valid only when (health & kNoData) == 0
  std::uint16_t health = 0;          // bmp085_health bits
  std::uint8_t retries = 0;          // retries spent on this sample's transfers
};

struct Bmp085Counters {
  std::uint32_t bus_errors = 0;      // transfers that failed after all retries
  std::uint32_t retries = 0;
  std::uint32_t late_reads = 0;
  std::uint32_t out_of_range = 0;
  std::uint32_t stuck_events = 0;
  std::uint32_t probe_failures = 0;
  std::uint32_t calibration_failures = 0;
  std::uint32_t overruns = 0;
  std::uint32_t samples_lost = 0;    // delivered but never taken before the queue filled
  std::uint32_t sco_unconfirmed = 0; // results read with SCO set, the chip not having shown SCO
};

enum class Bmp085State : std::uint8_t {
  idle,        // begin() not called, or probe/calibration failed (retry with begin())
  probing,
  calibrating,
  ready,       // calibrated, waiting for start_sample()
  sampling,
};

class Bmp085 {
 public:
  static constexpr std::uint8_t kDefaultAddress7 = 0x77;

  explicit Bmp085(bsp::I2cBus& bus, std::uint8_t address7 = kDefaultAddress7);

  // Applies `config` if check_config() accepts it; otherwise keeps the old one.
  Bmp085ConfigStatus configure(const Bmp085Config& config);
  [[nodiscard]] const Bmp085Config& config() const { return config_; }

  // Starts probe + calibration; progress through poll(). state() ends in ready or idle.
  void begin(std::uint32_t now_us);
  // At each tick: starts the conversions for one sample, labelled `tag` (the sample it comes
  // back with carries it). If the previous sample has not finished, it is abandoned first and
  // delivered flagged kOverrun with its own tag: the two may then both be waiting to be taken
  // (a new sample can end at once, e.g. on an address NACK).
  void start_sample(std::uint32_t now_us, std::uint32_t tag);
  // Advances the state machine; call on every event (timer, I2C completion).
  void poll(std::uint32_t now_us);
  // The next time poll() has something to do; only meaningful while busy().
  [[nodiscard]] std::uint32_t next_event_us() const { return next_event_us_; }
  [[nodiscard]] bool busy() const;

  // An end-of-conversion signal (EOC pin interrupt): the conversion being waited for is done,
  // so its result is read at the next poll() instead of at the datasheet deadline. Ignored
  // unless a conversion is being waited for.
  void end_of_conversion(std::uint32_t now_us);

  // While a transfer is pending, poll() asks to be called again after kPendingPollUs (or on
  // the I2C completion event), and abandons the transfer as a timeout after kTransferTimeoutUs.
  static constexpr std::uint32_t kPendingPollUs = 100;
  static constexpr std::uint32_t kTransferTimeoutUs = 5000;
  // A chip found still converting (SCO = 1) at the deadline is left alone this long before
  // SCO is read again. 1 ms, not one margin: each re-check is a transfer while the chip
  // converts (which the datasheet advises against), so they are kept few (at most about 15 in a
  // 20 ms period), and 1 ms of extra latency is small against the 20 ms period. Independent of
  // conversion_margin_us, which may be configured to 0.
  static constexpr std::uint32_t kLateRecheckUs = 1000;
  // At most this many re-checks per conversion, whatever the sample period.
  static constexpr std::uint8_t kMaxLateRechecks = 16;

  // Finished samples, one per start_sample(), oldest first. Up to kDeliveryQueueLength wait
  // to be taken; the caller takes them all after each start_sample() and poll().
  static constexpr std::uint8_t kDeliveryQueueLength = 2;
  [[nodiscard]] bool sample_available() const { return delivered_count_ > 0; }
  Bmp085Sample take_sample();

  [[nodiscard]] Bmp085State state() const { return state_; }
  [[nodiscard]] bool calibrated() const { return calibrated_; }
  [[nodiscard]] const Bmp085Calibration& calibration() const { return calibration_; }
  [[nodiscard]] const Bmp085Counters& counters() const { return counters_; }
  // Health bits of the last begin() (kWrongChipId, kBusError, kCalibrationInvalid...).
  [[nodiscard]] std::uint16_t init_health() const { return init_health_; }

 private:
  enum class Phase : std::uint8_t {
    none,
    probe,              // read 0xD0
    reset,              // write 0xE0 = 0xB6, then kStartUpUs of silence
    calibration_block,  // read 22 bytes at 0xAA
    calibration_word,   // fallback: read word calibration_word_ at 0xAA + 2 * word
    temperature_start,  // write 0xF4 = 0x2E
    temperature_wait,
    temperature_check,  // read 0xF4: SCO must be 0
    temperature_read,   // read 0xF6..0xF7
    pressure_start,     // write 0xF4 = 0x34 + (oss << 6)
    pressure_wait,
    pressure_check,     // read 0xF4: SCO must be 0
    pressure_read,      // read 0xF6..0xF8
  };

  // One step of the state machine; false when it has to wait (for time or for the bus).
  bool step(std::uint32_t now_us);
  bool step_transfer(std::uint32_t now_us);
  void prepare_transfer(bsp::I2cTransfer& transfer);
  void on_transfer_done(bsp::I2cStatus status, std::uint32_t now_us);
  void on_transfer_ok(std::uint32_t now_us);
  void on_transfer_failed(bsp::I2cStatus status, std::uint32_t now_us);
  void enter_wait(Phase wait_phase, std::uint32_t conversion_us, std::uint32_t now_us);
  void on_sco_read(std::uint32_t now_us);
  void mark_late();
  void finish_init(std::uint16_t failure_health);
  void finish_sample(std::uint32_t now_us);
  void deliver(const Bmp085Sample& sample);
  void add_retry();
  [[nodiscard]] std::uint32_t quiet_window_limit_us() const;

  bsp::I2cBus& bus_;
  std::uint8_t address7_;
  Bmp085Config config_{};
  Bmp085State state_ = Bmp085State::idle;
  bool calibrated_ = false;
  std::uint32_t next_event_us_ = 0;
  Bmp085Calibration calibration_{};
  Bmp085Counters counters_{};
  std::uint16_t init_health_ = 0;

  // The transfer in progress (buffers stay valid until it ends, as bsp::I2cBus requires).
  Phase phase_ = Phase::none;
  bool transfer_active_ = false;
  std::uint8_t attempts_failed_ = 0;   // failed attempts of the current transfer
  std::uint32_t transfer_started_us_ = 0;
  std::uint8_t tx_[2] = {};
  std::uint8_t rx_[kCalibrationBytes] = {};
  std::uint8_t calibration_word_ = 0;
  std::uint8_t calibration_bytes_[kCalibrationBytes] = {};

  // No transfer to the chip before quiet_until_us_ while quiet_ (a conversion or the start-up
  // after a reset runs). Also the deadline of the conversion being waited for.
  bool quiet_ = false;
  std::uint32_t quiet_until_us_ = 0;
  // The conversion being waited for: an EOC signal was seen (no SCO read needed), it has been
  // counted late, and how many SCO re-checks it has had.
  bool eoc_seen_ = false;
  // The chip has cleared SCO at the end of a conversion: it implements the bit.
  bool sco_confirmed_ = false;
  bool conversion_late_ = false;
  std::uint8_t late_rechecks_ = 0;

  // The sample being acquired and what persists between samples.
  Bmp085Sample sample_{};
  Bmp085Sample delivered_[kDeliveryQueueLength] = {};
  std::uint8_t delivered_first_ = 0;
  std::uint8_t delivered_count_ = 0;
  std::uint8_t sample_oss_ = 0;
  std::uint32_t sample_start_us_ = 0;  // the tick of the sample being acquired
  bool temperature_due_ = false;
  std::uint16_t samples_until_temperature_ = 0;
  bool have_temperature_ = false;
  std::uint16_t ut_ = 0;
  Bmp085Temperature temperature_{};
  bool have_last_up_ = false;
  std::uint32_t last_up_ = 0;
  std::uint16_t same_up_count_ = 0;
  bool stuck_reported_ = false;
};

}  // namespace wimu::drivers
