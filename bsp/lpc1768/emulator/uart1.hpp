// UART1 (UM10360 chapter 15, base 0x40010000, PCONP bit 4, PCLKSEL0 bits 9:8), the Bluetooth
// link: divisor latches and the fractional divider give the bit rate, bytes take 10 bit times
// (8N1) on the wire, 16-byte transmit and receive FIFOs, LSR (RDR, OE, THRE, TEMT, RXFE), IIR
// with its priorities (line status > receive data / character time-out > THRE) and the
// interrupt line. The host side is a serial port at `link_baud`: bytes the unit sends are
// recorded with the instant their stop bit ends; bytes the host sends arrive at the link rate.
// Failures: the UART used while unpowered (board.cpp), a frame format other than 8N1, a bit
// rate more than `baud_tolerance` off the link's (the host would read garbage), TXD1/RXD1 not
// routed to P0.15/P0.16, THR written with a full FIFO, autobaud, IrDA and RS-485 modes.
// Modem control (RTS/CTS) is stored; the host is taken to be always ready.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "bsp/lpc1768/emulator/peripheral.hpp"

namespace wimu::lpc1768emu {

class PinConnect;

struct UartLinkConfig {
  std::uint32_t link_baud = 115'200;
  double baud_tolerance = 0.02;
};

class Uart1 final : public Peripheral {
 public:
  static constexpr std::uint32_t kBase = 0x40010000u;
  static constexpr std::uint32_t kPconpBit = 1u << 4;
  static constexpr int kIrq = 6;
  static constexpr std::size_t kFifoBytes = 16;

  Uart1(ChipContext& chip, const PinConnect& pins, const UartLinkConfig& config)
      : chip_(chip), pins_(pins), config_(config) {
    reset();
  }

  [[nodiscard]] const char* name() const override { return "UART1"; }
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  void reset() override;
  [[nodiscard]] Picoseconds next_event_ps() const override;
  void advance_to(Picoseconds now_ps) override;
  [[nodiscard]] bool irq_asserted() const override { return interrupt_id() != 0x01u; }

  // Host -> unit: `bytes` start arriving at `at_ps`, back to back at the link rate (after any
  // bytes already on their way).
  void schedule_receive(Picoseconds at_ps, const std::vector<std::uint8_t>& bytes);
  // Unit -> host, in order, with the instant each byte's stop bit ended.
  [[nodiscard]] const std::vector<std::uint8_t>& sent() const { return sent_; }
  [[nodiscard]] const std::vector<Picoseconds>& sent_at_ps() const { return sent_at_ps_; }
  [[nodiscard]] std::uint32_t overruns() const { return overruns_; }
  [[nodiscard]] double configured_baud() const;

 private:
  [[nodiscard]] std::uint32_t interrupt_id() const;
  [[nodiscard]] Picoseconds byte_time_ps() const;
  [[nodiscard]] Picoseconds link_byte_time_ps() const;
  [[nodiscard]] std::size_t rx_trigger() const;
  bool check_line(std::uint32_t address);
  void start_shifting();

  ChipContext& chip_;
  const PinConnect& pins_;
  UartLinkConfig config_;
  std::uint32_t dll_ = 0;
  std::uint32_t dlm_ = 0;
  std::uint32_t ier_ = 0;
  std::uint32_t fcr_ = 0;
  std::uint32_t lcr_ = 0;
  std::uint32_t mcr_ = 0;
  std::uint32_t scr_ = 0;
  std::uint32_t fdr_ = 0x10;
  std::uint32_t ter_ = 0x80;
  std::deque<std::uint8_t> tx_fifo_;
  bool shifting_ = false;
  std::uint8_t shift_byte_ = 0;
  Picoseconds shift_done_ps_ = kNever;
  bool thre_pending_ = false;
  std::deque<std::uint8_t> rx_fifo_;
  bool overrun_ = false;
  Picoseconds rx_activity_ps_ = 0;
  struct Arrival {
    Picoseconds at_ps;
    std::uint8_t byte;
  };
  std::deque<Arrival> incoming_;
  std::vector<std::uint8_t> sent_;
  std::vector<Picoseconds> sent_at_ps_;
  std::uint32_t overruns_ = 0;
};

}  // namespace wimu::lpc1768emu
