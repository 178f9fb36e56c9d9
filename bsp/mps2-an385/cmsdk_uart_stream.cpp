#include "bsp/mps2-an385/cmsdk_uart_stream.hpp"

namespace wimu::bsp::mps2 {
namespace {
constexpr std::uint32_t kStateTxFull = 1u << 0;
constexpr std::uint32_t kStateRxFull = 1u << 1;
constexpr std::uint32_t kCtrlTxEnable = 1u << 0;
constexpr std::uint32_t kCtrlRxEnable = 1u << 1;
constexpr std::uint32_t kMinBaudDiv = 16;  // the CMSDK UART's lower limit
static_assert((CmsdkUartStream::kTxBufferBytes & (CmsdkUartStream::kTxBufferBytes - 1)) == 0,
              "the ring index mask needs a power of two");
}  // namespace

void CmsdkUartStream::begin(std::uint32_t bauddiv) {
  registers_.ctrl = 0;
  registers_.bauddiv = bauddiv < kMinBaudDiv ? kMinBaudDiv : bauddiv;
  registers_.ctrl = kCtrlTxEnable | kCtrlRxEnable;
}

void CmsdkUartStream::preload_input(const std::uint8_t* data, std::size_t length) {
  preload_ = data;
  preload_length_ = data == nullptr ? 0 : length;
}

std::size_t CmsdkUartStream::write_space() const { return kTxBufferBytes - queued_bytes(); }

std::size_t CmsdkUartStream::write(const std::uint8_t* data, std::size_t length) {
  const std::size_t space = write_space();
  const std::size_t taken = length < space ? length : space;
  for (std::size_t i = 0; i < taken; ++i) {
    tx_buffer_[tx_head_ & (kTxBufferBytes - 1)] = data[i];
    ++tx_head_;
  }
  pump();
  return taken;
}

std::size_t CmsdkUartStream::read(std::uint8_t* data, std::size_t capacity) {
  std::size_t count = 0;
  while (count < capacity && preload_length_ > 0) {
    data[count++] = *preload_++;
    --preload_length_;
  }
  while (count < capacity && (registers_.state & kStateRxFull) != 0) {
    data[count++] = static_cast<std::uint8_t>(registers_.data & 0xFFu);
  }
  return count;
}

void CmsdkUartStream::pump() {
  while (tx_tail_ != tx_head_ && (registers_.state & kStateTxFull) == 0) {
    registers_.data = tx_buffer_[tx_tail_ & (kTxBufferBytes - 1)];
    ++tx_tail_;
  }
}

void CmsdkUartStream::flush() {
  while (tx_tail_ != tx_head_) {
    pump();
  }
}

}  // namespace wimu::bsp::mps2
