// Interrupt-driven LPC17xx UART as a bsp::ByteStream: write() copies into a transmit ring
// and never waits; the THRE interrupt refills the 16-byte hardware FIFO from it. Received
// bytes go from the RX FIFO into a receive ring in the interrupt; read() drains it. Line
// errors are counted: an overrun (bytes lost in the hardware FIFO), a framing or parity error
// or a break (that byte is discarded), and bytes dropped because the receive ring was full.
//
// A template over the register-block type: on the board it is UartRegisters placed at the
// UART's address; in a test, a type whose THR and RBR act like the FIFOs.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/byte_stream.hpp"
#include "bsp/lpc1768/drivers/byte_ring.hpp"
#include "bsp/lpc1768/drivers/interrupt_lock.hpp"
#include "bsp/lpc1768/drivers/uart_divisor.hpp"
#include "bsp/lpc1768/drivers/uart_registers.hpp"

namespace wimu::bsp::lpc1768 {

struct UartConfig {
  std::uint32_t pclk_hz = 25'000'000;
  std::uint32_t baud = 115'200;
  bool hardware_flow_control = false;  // UART1 only: automatic RTS/CTS
};

struct UartCounters {
  std::uint32_t overruns = 0;
  std::uint32_t framing_errors = 0;
  std::uint32_t parity_errors = 0;
  std::uint32_t breaks = 0;
  std::uint32_t rx_dropped = 0;  // receive ring full
};

template <typename Registers>
class Uart final : public bsp::ByteStream {
 public:
  Uart(Registers& regs, std::uint8_t* tx_storage, std::uint32_t tx_capacity,
       std::uint8_t* rx_storage, std::uint32_t rx_capacity)
      : regs_(regs), tx_(tx_storage, tx_capacity), rx_(rx_storage, rx_capacity) {}
  Uart(const Uart&) = delete;
  Uart& operator=(const Uart&) = delete;

  // 8N1 at the configured rate. False (and the UART left untouched) when no divisor reaches
  // the rate within 1.5 %.
  bool init(const UartConfig& config) {
    const UartDivisor div = compute_uart_divisor(config.pclk_hz, config.baud);
    if (!div.ok || div.error_ppm >= 15'000u) return false;
    regs_.ier_dlm = 0;
    regs_.lcr = uart::kLcrDlab | uart::kLcr8N1;
    regs_.rbr_thr_dll = div.dl & 0xFFu;
    regs_.ier_dlm = (div.dl >> 8) & 0xFFu;
    regs_.fdr = div.fdr();
    regs_.lcr = uart::kLcr8N1;
    regs_.iir_fcr = uart::kFcrEnable | uart::kFcrRxReset | uart::kFcrTxReset | uart::kFcrRxTrigger8;
    regs_.mcr = config.hardware_flow_control ? (uart::kMcrAutoRts | uart::kMcrAutoCts) : 0u;
    (void)regs_.lsr;  // clears stale line status
    tx_active_ = false;
    regs_.ier_dlm = uart::kIerRxData | uart::kIerThre | uart::kIerRxLine;
    return true;
  }

  [[nodiscard]] std::size_t write_space() const override { return tx_.free_space(); }

  std::size_t write(const std::uint8_t* data, std::size_t length) override {
    const std::size_t taken = tx_.push(data, length);
    if (taken > 0) {
      // When the transmitter is idle no THRE interrupt is coming: start it here. Masked, so
      // the interrupt cannot refill the FIFO at the same time.
      const InterruptLock lock;
      if (!tx_active_) fill_tx_fifo();
    }
    return taken;
  }

  std::size_t read(std::uint8_t* data, std::size_t capacity) override {
    return rx_.pop(data, capacity);
  }

  // The UART's interrupt handler.
  void on_interrupt() {
    for (;;) {
      const std::uint32_t iir = regs_.iir_fcr;  // reading IIR acknowledges THRE
      if ((iir & uart::kIirNonePending) != 0) return;
      switch (iir & uart::kIirIdMask) {
        case uart::kIirRxLine:
        case uart::kIirRxData:
        case uart::kIirRxTimeout:
          drain_rx_fifo();
          break;
        case uart::kIirThre:
          fill_tx_fifo();
          break;
        default:
          (void)regs_.msr;  // modem status change (UART1): reading MSR clears it
          break;
      }
    }
  }

  [[nodiscard]] const UartCounters& counters() const { return counters_; }
  [[nodiscard]] bool transmitting() const { return tx_active_; }

 private:
  void fill_tx_fifo() {
    // Only called when the FIFO is empty (THRE interrupt, or idle transmitter).
    std::uint32_t n = 0;
    std::uint8_t byte = 0;
    while (n < uart::kTxFifoBytes && tx_.pop(byte)) {
      regs_.rbr_thr_dll = byte;
      ++n;
    }
    tx_active_ = n > 0;
  }

  void drain_rx_fifo() {
    for (;;) {
      const std::uint32_t lsr = regs_.lsr;  // reading LSR clears its error bits
      if ((lsr & uart::kLsrOverrun) != 0) ++counters_.overruns;
      if ((lsr & uart::kLsrRxReady) == 0) return;
      const auto byte = static_cast<std::uint8_t>(regs_.rbr_thr_dll);
      if ((lsr & uart::kLsrBreak) != 0) {
        ++counters_.breaks;
      } else if ((lsr & uart::kLsrFraming) != 0) {
        ++counters_.framing_errors;
      } else if ((lsr & uart::kLsrParity) != 0) {
        ++counters_.parity_errors;
      } else if (!rx_.push(byte)) {
        ++counters_.rx_dropped;
      }
    }
  }

  Registers& regs_;
  ByteRing tx_;
  ByteRing rx_;
  volatile bool tx_active_ = false;
  UartCounters counters_{};
};

}  // namespace wimu::bsp::lpc1768
