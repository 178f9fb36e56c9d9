// Single-producer single-consumer byte ring over storage the owner provides (a power-of-two
// size). One side runs in an interrupt handler, the other in the main loop: each index is
// written by one side only and read by the other, and a 32-bit aligned store is atomic on the
// Cortex-M3, so no lock is needed. The indices run freely and wrap modulo 2^32; the
// difference head - tail is the fill level.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace wimu::bsp::lpc1768 {

class ByteRing {
 public:
  // `capacity` must be a power of two (the board's buffers are 256 and 128 bytes).
  ByteRing(std::uint8_t* storage, std::uint32_t capacity)
      : storage_(storage), mask_(capacity - 1u) {}
  ByteRing(const ByteRing&) = delete;
  ByteRing& operator=(const ByteRing&) = delete;

  [[nodiscard]] static constexpr bool valid_capacity(std::uint32_t capacity) {
    return capacity != 0 && (capacity & (capacity - 1u)) == 0;
  }
  [[nodiscard]] std::uint32_t capacity() const { return mask_ + 1u; }
  [[nodiscard]] std::uint32_t size() const { return head_ - tail_; }
  [[nodiscard]] std::uint32_t free_space() const { return capacity() - size(); }
  [[nodiscard]] bool empty() const { return head_ == tail_; }

  // Producer side.
  bool push(std::uint8_t byte) {
    const std::uint32_t head = head_;
    if (head - tail_ == capacity()) return false;
    storage_[head & mask_] = byte;
    std::atomic_signal_fence(std::memory_order_release);  // byte stored before it is published
    head_ = head + 1u;
    return true;
  }
  std::size_t push(const std::uint8_t* data, std::size_t length) {
    std::size_t n = 0;
    while (n < length && push(data[n])) ++n;
    return n;
  }

  // Consumer side.
  bool pop(std::uint8_t& byte) {
    const std::uint32_t tail = tail_;
    if (head_ == tail) return false;
    byte = storage_[tail & mask_];
    std::atomic_signal_fence(std::memory_order_release);  // byte read before the slot is freed
    tail_ = tail + 1u;
    return true;
  }
  std::size_t pop(std::uint8_t* out, std::size_t capacity_bytes) {
    std::size_t n = 0;
    while (n < capacity_bytes && pop(out[n])) ++n;
    return n;
  }

 private:
  std::uint8_t* storage_;
  std::uint32_t mask_;
  volatile std::uint32_t head_ = 0;
  volatile std::uint32_t tail_ = 0;
};

}  // namespace wimu::bsp::lpc1768
