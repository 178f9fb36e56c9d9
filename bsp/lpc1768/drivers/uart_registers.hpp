// LPC17xx UART register block (UM10360 chapters 14/15; UART0 0x4000C000, UART1 0x40010000,
// UART2 0x40098000, UART3 0x4009C000). Offset 0 is RBR (read) / THR (write) / DLL (DLAB = 1),
// offset 4 IER / DLM (DLAB = 1), offset 8 IIR (read) / FCR (write).
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct UartRegisters {
  volatile std::uint32_t rbr_thr_dll;  // 0x00
  volatile std::uint32_t ier_dlm;      // 0x04
  volatile std::uint32_t iir_fcr;      // 0x08
  volatile std::uint32_t lcr;          // 0x0C
  volatile std::uint32_t mcr;          // 0x10 (UART1 only: modem control, auto RTS/CTS)
  volatile std::uint32_t lsr;          // 0x14
  volatile std::uint32_t msr;          // 0x18
  volatile std::uint32_t scr;          // 0x1C
  volatile std::uint32_t acr;          // 0x20
  std::uint32_t reserved0;
  volatile std::uint32_t fdr;          // 0x28 DIVADDVAL 3:0, MULVAL 7:4
  std::uint32_t reserved1;
  volatile std::uint32_t ter;          // 0x30
};
static_assert(offsetof(UartRegisters, lsr) == 0x14);
static_assert(offsetof(UartRegisters, fdr) == 0x28);
static_assert(offsetof(UartRegisters, ter) == 0x30);

namespace uart {
// IER
inline constexpr std::uint32_t kIerRxData = 1u << 0;
inline constexpr std::uint32_t kIerThre = 1u << 1;
inline constexpr std::uint32_t kIerRxLine = 1u << 2;
// IIR: bit 0 = 1 means no interrupt pending; bits 3:1 identify it.
inline constexpr std::uint32_t kIirNonePending = 1u << 0;
inline constexpr std::uint32_t kIirIdMask = 0x0Eu;
inline constexpr std::uint32_t kIirThre = 0x02u;
inline constexpr std::uint32_t kIirRxData = 0x04u;
inline constexpr std::uint32_t kIirRxLine = 0x06u;
inline constexpr std::uint32_t kIirRxTimeout = 0x0Cu;
// FCR: enable + reset both FIFOs, RX trigger level 8 bytes (bits 7:6 = 10).
inline constexpr std::uint32_t kFcrEnable = 1u << 0;
inline constexpr std::uint32_t kFcrRxReset = 1u << 1;
inline constexpr std::uint32_t kFcrTxReset = 1u << 2;
inline constexpr std::uint32_t kFcrRxTrigger8 = 2u << 6;
// LCR
inline constexpr std::uint32_t kLcr8N1 = 0x03u;
inline constexpr std::uint32_t kLcrDlab = 1u << 7;
// LSR
inline constexpr std::uint32_t kLsrRxReady = 1u << 0;
inline constexpr std::uint32_t kLsrOverrun = 1u << 1;
inline constexpr std::uint32_t kLsrParity = 1u << 2;
inline constexpr std::uint32_t kLsrFraming = 1u << 3;
inline constexpr std::uint32_t kLsrBreak = 1u << 4;
inline constexpr std::uint32_t kLsrThrEmpty = 1u << 5;
// MCR (UART1): automatic RTS / CTS flow control
inline constexpr std::uint32_t kMcrAutoRts = 1u << 6;
inline constexpr std::uint32_t kMcrAutoCts = 1u << 7;
// The transmit FIFO holds 16 bytes.
inline constexpr std::uint32_t kTxFifoBytes = 16;
}  // namespace uart

}  // namespace wimu::bsp::lpc1768
