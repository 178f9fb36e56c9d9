#include "bsp/lpc1768/emulator/uart1.hpp"

#include <cmath>
#include <string>

#include "bsp/lpc1768/emulator/pin_connect.hpp"

namespace wimu::lpc1768emu {
namespace {
constexpr std::uint8_t kPclkReg = 0;
constexpr std::uint8_t kPclkShift = 8;
constexpr std::uint32_t kLcr8N1 = 0x03u;
constexpr std::uint32_t kLcrDlab = 0x80u;
constexpr double kBitsPerByte = 10.0;  // start + 8 data + stop
// The receiver flags a character time-out after 3.5 to 4.5 character times (UM10360 15.4.5).
constexpr Picoseconds kTimeoutCharacters = 4;
}  // namespace

void Uart1::reset() {
  dll_ = 1;
  dlm_ = 0;
  ier_ = fcr_ = lcr_ = mcr_ = scr_ = 0;
  fdr_ = 0x10;
  ter_ = 0x80;
  tx_fifo_.clear();
  shifting_ = false;
  shift_done_ps_ = kNever;
  thre_pending_ = false;
  rx_fifo_.clear();
  overrun_ = false;
  rx_activity_ps_ = chip_.now_ps();
  // Bytes on the wire keep coming: the host does not know the unit reset.
}

double Uart1::configured_baud() const {
  const std::uint32_t divisor = dlm_ << 8 | dll_;
  const std::uint32_t mulval = (fdr_ >> 4) & 0xFu;
  const std::uint32_t divaddval = fdr_ & 0xFu;
  if (divisor == 0 || mulval == 0) return 0.0;
  const double pclk = chip_.pclk_hz(kPclkReg, kPclkShift);
  return pclk / (16.0 * divisor * (1.0 + static_cast<double>(divaddval) / mulval));
}

Picoseconds Uart1::byte_time_ps() const {
  const double baud = configured_baud();
  return static_cast<Picoseconds>(std::llround(kBitsPerByte / baud * 1e12));
}

Picoseconds Uart1::link_byte_time_ps() const {
  return static_cast<Picoseconds>(std::llround(kBitsPerByte / config_.link_baud * 1e12));
}

std::size_t Uart1::rx_trigger() const {
  switch ((fcr_ >> 6) & 3u) {
    case 1: return 4;
    case 2: return 8;
    case 3: return 14;
    default: return 1;
  }
}

bool Uart1::check_line(std::uint32_t address) {
  const double baud = configured_baud();
  const double link = config_.link_baud;
  if (baud <= 0.0 || std::fabs(baud - link) / link > config_.baud_tolerance) {
    chip_.fail("UART1 runs at " + std::to_string(static_cast<long>(baud)) + " baud, the link at " +
                   std::to_string(config_.link_baud) + " (divisor, FDR or PCLK wrong)",
               address);
    return false;
  }
  if ((lcr_ & 0x3Fu) != kLcr8N1) {
    chip_.fail("UART1 frame format is not 8N1 (LCR)", address);
    return false;
  }
  return true;
}

std::uint32_t Uart1::interrupt_id() const {
  if ((ier_ & 4u) != 0 && overrun_) return 0x06u;
  if ((ier_ & 1u) != 0 && rx_fifo_.size() >= rx_trigger()) return 0x04u;
  if ((ier_ & 1u) != 0 && !rx_fifo_.empty() &&
      chip_.now_ps() >= rx_activity_ps_ + kTimeoutCharacters * byte_time_ps()) {
    return 0x0Cu;
  }
  if ((ier_ & 2u) != 0 && thre_pending_) return 0x02u;
  return 0x01u;
}

void Uart1::start_shifting() {
  if (shifting_ || tx_fifo_.empty()) return;
  shift_byte_ = tx_fifo_.front();
  tx_fifo_.pop_front();
  shifting_ = true;
  shift_done_ps_ = chip_.now_ps() + byte_time_ps();
  if (tx_fifo_.empty()) thre_pending_ = true;  // the FIFO just ran empty
}

void Uart1::schedule_receive(Picoseconds at_ps, const std::vector<std::uint8_t>& bytes) {
  Picoseconds t = at_ps;
  if (!incoming_.empty() && incoming_.back().at_ps > t) t = incoming_.back().at_ps;
  for (std::uint8_t b : bytes) {
    t += link_byte_time_ps();
    incoming_.push_back({t, b});
  }
}

Picoseconds Uart1::next_event_ps() const {
  Picoseconds next = shifting_ ? shift_done_ps_ : kNever;
  if (!incoming_.empty() && incoming_.front().at_ps < next) next = incoming_.front().at_ps;
  if (!rx_fifo_.empty() && (ier_ & 1u) != 0) {
    const Picoseconds timeout = rx_activity_ps_ + kTimeoutCharacters * byte_time_ps();
    if (timeout > chip_.now_ps() && timeout < next) next = timeout;
  }
  return next;
}

void Uart1::advance_to(Picoseconds now_ps) {
  while (shifting_ && shift_done_ps_ <= now_ps) {
    sent_.push_back(shift_byte_);
    sent_at_ps_.push_back(shift_done_ps_);
    shifting_ = false;
    if (!tx_fifo_.empty()) {
      shift_byte_ = tx_fifo_.front();
      tx_fifo_.pop_front();
      shifting_ = true;
      shift_done_ps_ += byte_time_ps();
      if (tx_fifo_.empty()) thre_pending_ = true;
    }
  }
  while (!incoming_.empty() && incoming_.front().at_ps <= now_ps) {
    const Arrival a = incoming_.front();
    incoming_.pop_front();
    if ((fcr_ & 1u) == 0 || pins_.function(0, 16) != 1u) {
      chip_.fail("UART1 receives a byte while its FIFOs are off or RXD1 is not on P0.16",
                 kBase);
      return;
    }
    if (!check_line(kBase)) return;
    if (rx_fifo_.size() >= kFifoBytes) {
      overrun_ = true;
      ++overruns_;
    } else {
      rx_fifo_.push_back(a.byte);
    }
    rx_activity_ps_ = a.at_ps;
  }
}

std::uint32_t Uart1::read(std::uint32_t offset) {
  advance_to(chip_.now_ps());
  const bool dlab = (lcr_ & kLcrDlab) != 0;
  std::uint32_t v = 0;
  switch (offset) {
    case 0x00:
      if (dlab) return dll_;
      if (!rx_fifo_.empty()) {
        v = rx_fifo_.front();
        rx_fifo_.pop_front();
      }
      rx_activity_ps_ = chip_.now_ps();
      break;
    case 0x04: return dlab ? dlm_ : ier_;
    case 0x08:
      v = interrupt_id() | ((fcr_ & 1u) != 0 ? 0xC0u : 0u);
      if ((v & 0x0Fu) == 0x02u) thre_pending_ = false;  // reading IIR clears THRE
      break;
    case 0x0C: return lcr_;
    case 0x10: return mcr_;
    case 0x14:
      v = (rx_fifo_.empty() ? 0u : 1u) | (overrun_ ? 2u : 0u) |
          (tx_fifo_.empty() ? 0x20u : 0u) | (tx_fifo_.empty() && !shifting_ ? 0x40u : 0u);
      overrun_ = false;
      break;
    case 0x18: return 0x10u;  // MSR: CTS asserted by the host
    case 0x1C: return scr_;
    case 0x20: return 0;
    case 0x28: return fdr_;
    case 0x30: return ter_;
    default:
      chip_.fail("UART1: read of a register the model does not know", kBase + offset);
      return 0;
  }
  chip_.peripheral_changed();
  return v;
}

void Uart1::write(std::uint32_t offset, std::uint32_t value) {
  advance_to(chip_.now_ps());
  const bool dlab = (lcr_ & kLcrDlab) != 0;
  switch (offset) {
    case 0x00:
      if (dlab) {
        dll_ = value & 0xFFu;
        break;
      }
      if (pins_.function(0, 15) != 1u) {
        chip_.fail("UART1 transmits while TXD1 is not on P0.15 (PINSEL0)", kBase + offset);
        return;
      }
      if (!check_line(kBase + offset)) return;
      if ((fcr_ & 1u) == 0) {
        chip_.fail("UART1 used with its FIFOs disabled (FCR.0, UM10360 15.4.6)", kBase + offset);
        return;
      }
      if (tx_fifo_.size() >= kFifoBytes) {
        chip_.fail("UART1 THR written with a full transmit FIFO (the byte is lost)", kBase + offset);
        return;
      }
      tx_fifo_.push_back(static_cast<std::uint8_t>(value));
      thre_pending_ = false;  // writing THR clears THRE
      start_shifting();
      break;
    case 0x04:
      if (dlab) {
        dlm_ = value & 0xFFu;
        break;
      }
      if ((value & 0x380u) != 0 || (value & 8u) != 0) {
        chip_.fail("UART1 modem-status / auto-baud / CTS interrupts are not modelled", kBase + offset);
        return;
      }
      if ((value & 2u) != 0 && (ier_ & 2u) == 0 && tx_fifo_.empty()) thre_pending_ = true;
      ier_ = value & 7u;
      break;
    case 0x08:
      if ((value & 2u) != 0) {
        rx_fifo_.clear();
        overrun_ = false;
      }
      if ((value & 4u) != 0) tx_fifo_.clear();
      fcr_ = value & 0xC1u;
      break;
    case 0x0C: lcr_ = value & 0xFFu; break;
    case 0x10: mcr_ = value & 0xDBu; break;
    case 0x1C: scr_ = value & 0xFFu; break;
    case 0x20:
      if (value != 0) chip_.fail("UART1 auto-baud (ACR) is not modelled", kBase + offset);
      break;
    case 0x28:
      if (((value >> 4) & 0xFu) == 0) {
        chip_.fail("UART1 FDR with MULVAL 0 (UM10360 15.4.12 requires 1..15)", kBase + offset);
        return;
      }
      fdr_ = value & 0xFFu;
      break;
    case 0x30: ter_ = value & 0x80u; break;
    default:
      chip_.fail("UART1: write to a register the model does not know", kBase + offset);
      return;
  }
  chip_.peripheral_changed();
}

}  // namespace wimu::lpc1768emu
