// LPC17xx CAN controller (CAN1 on this board) as a bsp::CanBus. Polled, one context: send(),
// receive() and service() are called from the main loop only (the application's 50 Hz path),
// so no interrupt shares the queue and no lock is needed.
//
// Transmit: three hardware buffers plus a software ring. send() never waits: it frees what the
// controller has sent, fills free buffers from the ring, then queues the frame; with the ring
// full the frame is dropped and counted. Frames leave in FIFO order: the controller runs in
// TPM mode (lowest TFI.PRIO first) and buffers get increasing PRIO values; when the values run
// out the driver waits until all three buffers are free before starting again at 0, so no
// wrap ever reorders frames (a sample's three frames stay in order for the receiver).
//
// Errors: TEC/REC come from GSR. On bus-off the controller enters reset mode by itself; the
// next service() counts the event, counts the frames that were in the hardware buffers as
// dropped, and clears RM, which starts the recovery the standard demands (128 x 11 recessive
// bits) before the controller rejoins the bus; the ring keeps filling meanwhile.
//
// Before init() the board powers CAN1 (PCONP.PCCAN1, bit 13), sets PCLK_CAN1 and PCLK_ACF to
// the same divider (PCLKSEL0 bits 27:26 and 31:30; UM10360 requires them equal) and selects the
// pins (RD1/TD1 on P0.0/P0.1, function 1, or P0.21/P0.22, function 3).
#pragma once

#include <cstdint>

#include "bsp/can_bus.hpp"
#include "bsp/lpc1768/drivers/can_bit_timing.hpp"
#include "bsp/lpc1768/drivers/can_registers.hpp"

namespace wimu::bsp::lpc1768 {

struct CanConfig {
  std::uint32_t pclk_hz = 25'000'000;
  std::uint32_t bitrate = 500'000;
  std::uint16_t sample_point_permille = 875;
};

struct CanDriverCounters {
  std::uint32_t frames_sent = 0;
  std::uint32_t frames_dropped = 0;    // ring full, invalid frame, or lost at bus-off
  std::uint32_t bus_off_events = 0;
  std::uint32_t rx_overruns = 0;       // DOS: a frame was lost in the receive buffer
  std::uint32_t rx_frames = 0;
};

template <typename Registers, typename FilterModeRegister, std::uint32_t kRingFrames = 16>
class CanController final : public bsp::CanBus {
  static_assert(kRingFrames >= 1 && kRingFrames <= 256, "ring of 1..256 frames");

 public:
  static constexpr unsigned kHardwareBuffers = 3;

  CanController(Registers& regs, FilterModeRegister& afmr) : regs_(regs), afmr_(afmr) {}
  CanController(const CanController&) = delete;
  CanController& operator=(const CanController&) = delete;

  // Reset mode, bit timing, counters cleared, acceptance filter bypassed (every frame
  // received), then operating mode with FIFO transmit order. False (controller left in reset
  // mode, off the bus) when the clock cannot make the bit rate.
  bool init(const CanConfig& config) {
    regs_.mod = can::kModReset;
    regs_.ier = 0;  // polled
    const CanBitTiming timing =
        compute_can_bit_timing(config.pclk_hz, config.bitrate, config.sample_point_permille);
    timing_ = timing;
    if (!timing.ok) return false;
    regs_.btr = timing.btr();
    regs_.gsr = 0;  // TXERR/RXERR, writable in reset mode only
    afmr_ = can::kAfmrBypass;
    head_ = tail_ = count_ = 0;
    pending_mask_ = 0;
    next_priority_ = 0;
    in_bus_off_ = false;
    regs_.mod = can::kModTxPriority;  // RM = 0: join the bus
    initialised_ = true;
    return true;
  }

  bool send(const bsp::CanFrame& frame) override {
    if (!initialised_ || frame.dlc > 8 || frame.id > (frame.extended ? 0x1FFFFFFFu : 0x7FFu)) {
      ++counters_.frames_dropped;
      return false;
    }
    service();
    if (count_ == kRingFrames) {
      ++counters_.frames_dropped;
      return false;
    }
    ring_[head_] = frame;
    head_ = (head_ + 1u) % kRingFrames;
    ++count_;
    load_buffers();
    return true;
  }

  bool receive(bsp::CanFrame& frame) override {
    service();
    if (!initialised_) return false;
    for (;;) {
      const std::uint32_t gsr = regs_.gsr;
      if ((gsr & can::kGsrOverrun) != 0) {
        ++counters_.rx_overruns;
        regs_.cmr = can::kCmrClearOverrun;
      }
      if ((gsr & can::kGsrRxReady) == 0) return false;
      const std::uint32_t rfs = regs_.rfs;
      const std::uint32_t rid = regs_.rid;
      const std::uint32_t rda = regs_.rda;
      const std::uint32_t rdb = regs_.rdb;
      regs_.cmr = can::kCmrReleaseRx;
      const auto dlc = static_cast<std::uint8_t>((rfs >> can::kFrameDlcShift) & 0xFu);
      if ((rfs & can::kFrameRtr) != 0 || dlc > 8) continue;  // remote frames carry no data
      bsp::CanFrame out;
      out.extended = (rfs & can::kFrameExtended) != 0;
      out.id = rid & (out.extended ? 0x1FFFFFFFu : 0x7FFu);
      out.dlc = dlc;
      for (unsigned i = 0; i < 4; ++i) {
        out.data[i] = static_cast<std::uint8_t>((rda >> (8u * i)) & 0xFFu);
        out.data[4 + i] = static_cast<std::uint8_t>((rdb >> (8u * i)) & 0xFFu);
      }
      ++counters_.rx_frames;
      frame = out;
      return true;
    }
  }

  [[nodiscard]] bsp::CanErrorCounters counters() const override {
    const std::uint32_t gsr = regs_.gsr;
    bsp::CanErrorCounters out;
    out.transmit_errors = static_cast<std::uint8_t>((gsr >> can::kGsrTxErrShift) & 0xFFu);
    out.receive_errors = static_cast<std::uint8_t>((gsr >> can::kGsrRxErrShift) & 0xFFu);
    out.bus_off_events = static_cast<std::uint16_t>(counters_.bus_off_events & 0xFFFFu);
    out.frames_dropped = static_cast<std::uint16_t>(counters_.frames_dropped & 0xFFFFu);
    return out;
  }

  // Frees sent buffers, handles bus-off, refills buffers from the ring. send() and receive()
  // call it; a board may also call it when idle so the ring drains between samples.
  void service() {
    if (!initialised_) return;
    const std::uint32_t gsr = regs_.gsr;
    if ((gsr & can::kGsrBusOff) != 0) {
      if (!in_bus_off_) {
        in_bus_off_ = true;
        ++counters_.bus_off_events;
        // Entering reset mode aborted whatever was waiting in the hardware buffers.
        counters_.frames_dropped += popcount3(pending_mask_);
        pending_mask_ = 0;
        next_priority_ = 0;
      }
      if ((regs_.mod & can::kModReset) != 0) regs_.mod = can::kModTxPriority;  // start recovery
      return;
    }
    in_bus_off_ = false;
    reap_sent();
    load_buffers();
  }

  [[nodiscard]] const CanDriverCounters& driver_counters() const { return counters_; }
  [[nodiscard]] const CanBitTiming& bit_timing() const { return timing_; }
  [[nodiscard]] std::uint32_t queued() const { return count_; }
  [[nodiscard]] bool bus_off() const { return in_bus_off_; }

 private:
  static std::uint32_t popcount3(std::uint8_t mask) {
    return (mask & 1u) + ((mask >> 1) & 1u) + ((mask >> 2) & 1u);
  }

  void reap_sent() {
    if (pending_mask_ == 0) return;
    const std::uint32_t sr = regs_.sr;
    for (unsigned b = 0; b < kHardwareBuffers; ++b) {
      const auto bit = static_cast<std::uint8_t>(1u << b);
      if ((pending_mask_ & bit) != 0 && (sr & can::kSrTxReleased(b)) != 0) {
        pending_mask_ = static_cast<std::uint8_t>(pending_mask_ & ~bit);
        if ((sr & can::kSrTxComplete(b)) != 0) {
          ++counters_.frames_sent;
        } else {
          ++counters_.frames_dropped;  // released without completing: aborted
        }
      }
    }
  }

  void load_buffers() {
    if (in_bus_off_) return;
    while (count_ > 0) {
      if (pending_mask_ == 0) next_priority_ = 0;  // nothing in flight: restart the order
      if (next_priority_ > 0xFFu) return;           // wait for all buffers to drain
      unsigned free_buffer = kHardwareBuffers;
      for (unsigned b = 0; b < kHardwareBuffers; ++b) {
        if ((pending_mask_ & (1u << b)) == 0) {
          free_buffer = b;
          break;
        }
      }
      if (free_buffer == kHardwareBuffers) return;
      const bsp::CanFrame& f = ring_[tail_];
      write_tx_buffer(free_buffer, f);
      regs_.cmr = can::kCmrTransmit | can::kCmrSelectTx(free_buffer);
      pending_mask_ = static_cast<std::uint8_t>(pending_mask_ | (1u << free_buffer));
      tail_ = (tail_ + 1u) % kRingFrames;
      --count_;
    }
  }

  void write_tx_buffer(unsigned buffer, const bsp::CanFrame& f) {
    std::uint32_t tda = 0;
    std::uint32_t tdb = 0;
    for (unsigned i = 0; i < 4; ++i) {
      tda |= static_cast<std::uint32_t>(f.data[i]) << (8u * i);
      tdb |= static_cast<std::uint32_t>(f.data[4 + i]) << (8u * i);
    }
    regs_.tx[buffer].tfi = (next_priority_ & 0xFFu) |
                           (static_cast<std::uint32_t>(f.dlc) << can::kFrameDlcShift) |
                           (f.extended ? can::kFrameExtended : 0u);
    regs_.tx[buffer].tid = f.id;
    regs_.tx[buffer].tda = tda;
    regs_.tx[buffer].tdb = tdb;
    ++next_priority_;
  }

  Registers& regs_;
  FilterModeRegister& afmr_;
  CanBitTiming timing_{};
  bsp::CanFrame ring_[kRingFrames]{};
  std::uint32_t head_ = 0;
  std::uint32_t tail_ = 0;
  std::uint32_t count_ = 0;
  std::uint8_t pending_mask_ = 0;   // hardware buffers holding a frame not yet sent
  std::uint32_t next_priority_ = 0;
  bool in_bus_off_ = false;
  bool initialised_ = false;
  CanDriverCounters counters_{};
};

}  // namespace wimu::bsp::lpc1768
