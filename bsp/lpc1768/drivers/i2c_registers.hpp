// LPC17xx I2C controller register block (UM10360 chapter 19; I2C0 0x4001C000,
// I2C1 0x4005C000, I2C2 0x400A0000).
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct I2cRegisters {
  volatile std::uint32_t conset;  // 0x00 I2CONSET: write 1 to set AA/SI/STO/STA/I2EN
  volatile std::uint32_t stat;    // 0x04 I2STAT: status code (multiple of 8)
  volatile std::uint32_t dat;     // 0x08 I2DAT
  volatile std::uint32_t adr0;    // 0x0C
  volatile std::uint32_t sclh;    // 0x10 I2SCLH: SCL high time in PCLK cycles
  volatile std::uint32_t scll;    // 0x14 I2SCLL: SCL low time in PCLK cycles
  volatile std::uint32_t conclr;  // 0x18 I2CONCLR: write 1 to clear AA/SI/STA/I2EN
};
static_assert(offsetof(I2cRegisters, sclh) == 0x10);
static_assert(offsetof(I2cRegisters, conclr) == 0x18);

namespace i2c {
inline constexpr std::uint32_t kAa = 1u << 2;
inline constexpr std::uint32_t kSi = 1u << 3;
inline constexpr std::uint32_t kSto = 1u << 4;
inline constexpr std::uint32_t kSta = 1u << 5;
inline constexpr std::uint32_t kEn = 1u << 6;

// Master status codes (UM10360 tables 399 and 400).
inline constexpr std::uint32_t kBusError = 0x00;
inline constexpr std::uint32_t kStartSent = 0x08;
inline constexpr std::uint32_t kRepeatedStartSent = 0x10;
inline constexpr std::uint32_t kAddressWriteAck = 0x18;
inline constexpr std::uint32_t kAddressWriteNack = 0x20;
inline constexpr std::uint32_t kDataWriteAck = 0x28;
inline constexpr std::uint32_t kDataWriteNack = 0x30;
inline constexpr std::uint32_t kArbitrationLost = 0x38;
inline constexpr std::uint32_t kAddressReadAck = 0x40;
inline constexpr std::uint32_t kAddressReadNack = 0x48;
inline constexpr std::uint32_t kDataReadAck = 0x50;
inline constexpr std::uint32_t kDataReadNack = 0x58;
inline constexpr std::uint32_t kNoInformation = 0xF8;
}  // namespace i2c

}  // namespace wimu::bsp::lpc1768
