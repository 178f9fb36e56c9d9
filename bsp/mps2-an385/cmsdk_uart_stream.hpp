// The CMSDK APB UART of the mps2-an385 (UART0 at 0x40004000, the port QEMU's `-serial` shows)
// as the board's byte stream. The transmitter holds one byte, so frames go into a software
// ring buffer first: write() never waits, and a frame that does not fit is refused whole by
// the caller (it checks write_space()), exactly as on the Bluetooth UART of the LPC1768.
// pump() hands queued bytes to the transmitter while it has room; the main loop calls it, and
// flush() before it lets (virtual) time pass, so at virtual speed the UART never backs up.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/byte_stream.hpp"

namespace wimu::bsp::mps2 {

// ARM CMSDK APB UART register block (CMSDK TRM, DDI 0479; QEMU hw/char/cmsdk-apb-uart.c).
struct CmsdkUartRegisters {
  volatile std::uint32_t data;       // 0x00: write = transmit, read = receive
  volatile std::uint32_t state;      // 0x04: bit 0 TX full, bit 1 RX full (+ overrun bits)
  volatile std::uint32_t ctrl;       // 0x08: bit 0 TX enable, bit 1 RX enable
  volatile std::uint32_t intstatus;  // 0x0C
  volatile std::uint32_t bauddiv;    // 0x10: PCLK / baud, at least 16
};

inline constexpr std::uintptr_t kUart0Base = 0x40004000u;

class CmsdkUartStream final : public ByteStream {
 public:
  static constexpr std::size_t kTxBufferBytes = 4096;  // a power of two

  explicit CmsdkUartStream(CmsdkUartRegisters& registers) : registers_(registers) {}

  // Enables transmitter and receiver at PCLK / bauddiv (QEMU's PCLK is 25 MHz).
  void begin(std::uint32_t bauddiv);

  // Bytes read() returns before any the receiver has: a command "typed" before the run starts.
  // `data` must outlive its consumption.
  void preload_input(const std::uint8_t* data, std::size_t length);

  [[nodiscard]] std::size_t write_space() const override;
  std::size_t write(const std::uint8_t* data, std::size_t length) override;
  std::size_t read(std::uint8_t* data, std::size_t capacity) override;

  // Moves queued bytes into the transmitter while it is not full. Never waits.
  void pump();
  // Waits until every queued byte has been handed to the transmitter.
  void flush();
  [[nodiscard]] std::size_t queued_bytes() const { return tx_head_ - tx_tail_; }

 private:
  CmsdkUartRegisters& registers_;
  std::uint8_t tx_buffer_[kTxBufferBytes] = {};
  // Free-running indices: head - tail is the fill level (unsigned wrap is intended).
  std::size_t tx_head_ = 0;
  std::size_t tx_tail_ = 0;
  const std::uint8_t* preload_ = nullptr;
  std::size_t preload_length_ = 0;
};

}  // namespace wimu::bsp::mps2
