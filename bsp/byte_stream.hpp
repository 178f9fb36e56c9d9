// A non-blocking byte stream: the Bluetooth UART on the board; a file, stdout or a
// pseudo-terminal on the PC. Neither call ever waits: the sample path must not stall on the
// transport, so a caller checks write_space() and drops (and counts) a frame that does not fit.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp {

class ByteStream {
 public:
  // Bytes that write() would accept right now.
  [[nodiscard]] virtual std::size_t write_space() const = 0;
  // Queues up to `length` bytes; returns how many were taken (all of them if length <=
  // write_space()).
  virtual std::size_t write(const std::uint8_t* data, std::size_t length) = 0;
  // Moves up to `capacity` received bytes into `data`; returns how many.
  virtual std::size_t read(std::uint8_t* data, std::size_t capacity) = 0;

 protected:
  ByteStream() = default;
  ~ByteStream() = default;
  ByteStream(const ByteStream&) = default;
  ByteStream& operator=(const ByteStream&) = default;
};

}  // namespace wimu::bsp
