// LPC17xx CAN controller register block (UM10360 chapter 16; CAN1 0x40044000, CAN2
// 0x40048000) and the acceptance filter's mode register AFMR (0x4003C000). The controller is
// SJA1000-like: BTR and the error counters are writable only in reset mode (MOD.RM = 1), and
// the controller sets RM itself on bus-off.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct CanTxBufferRegisters {
  volatile std::uint32_t tfi;  // PRIO 7:0, DLC 19:16, RTR 30, FF 31
  volatile std::uint32_t tid;  // identifier 10:0 or 28:0
  volatile std::uint32_t tda;  // data bytes 1..4 (byte 1 in bits 7:0)
  volatile std::uint32_t tdb;  // data bytes 5..8
};

struct CanRegisters {
  volatile std::uint32_t mod;  // 0x00
  volatile std::uint32_t cmr;  // 0x04 (write only)
  volatile std::uint32_t gsr;  // 0x08
  volatile std::uint32_t icr;  // 0x0C (read clears most bits)
  volatile std::uint32_t ier;  // 0x10
  volatile std::uint32_t btr;  // 0x14
  volatile std::uint32_t ewl;  // 0x18
  volatile std::uint32_t sr;   // 0x1C
  volatile std::uint32_t rfs;  // 0x20
  volatile std::uint32_t rid;  // 0x24
  volatile std::uint32_t rda;  // 0x28
  volatile std::uint32_t rdb;  // 0x2C
  CanTxBufferRegisters tx[3];  // 0x30, 0x40, 0x50
};
static_assert(offsetof(CanRegisters, btr) == 0x14);
static_assert(offsetof(CanRegisters, sr) == 0x1C);
static_assert(offsetof(CanRegisters, rdb) == 0x2C);
static_assert(offsetof(CanRegisters, tx) == 0x30);
static_assert(sizeof(CanRegisters) == 0x60);

inline constexpr std::uintptr_t kCan1Base = 0x40044000u;
inline constexpr std::uintptr_t kCan2Base = 0x40048000u;
inline constexpr std::uintptr_t kCanAfmrAddress = 0x4003C000u;

namespace can {
// MOD
inline constexpr std::uint32_t kModReset = 1u << 0;        // RM
inline constexpr std::uint32_t kModListenOnly = 1u << 1;   // LOM
inline constexpr std::uint32_t kModSelfTest = 1u << 2;     // STM
inline constexpr std::uint32_t kModTxPriority = 1u << 3;   // TPM: TX order by TFI.PRIO
// CMR
inline constexpr std::uint32_t kCmrTransmit = 1u << 0;        // TR
inline constexpr std::uint32_t kCmrAbort = 1u << 1;           // AT
inline constexpr std::uint32_t kCmrReleaseRx = 1u << 2;       // RRB
inline constexpr std::uint32_t kCmrClearOverrun = 1u << 3;    // CDO
inline constexpr std::uint32_t kCmrSelectTx(unsigned buffer) { return 1u << (5u + buffer); }
// GSR
inline constexpr std::uint32_t kGsrRxReady = 1u << 0;      // RBS
inline constexpr std::uint32_t kGsrOverrun = 1u << 1;      // DOS
inline constexpr std::uint32_t kGsrTxAvailable = 1u << 2;  // TBS: all three buffers free
inline constexpr std::uint32_t kGsrTxComplete = 1u << 3;   // TCS
inline constexpr std::uint32_t kGsrError = 1u << 6;        // ES: an error counter >= EWL
inline constexpr std::uint32_t kGsrBusOff = 1u << 7;       // BS
inline constexpr unsigned kGsrRxErrShift = 16;
inline constexpr unsigned kGsrTxErrShift = 24;
// SR: per transmit buffer n (0..2), at bits 8n + 2 (TBS, released) and 8n + 3 (TCS).
inline constexpr std::uint32_t kSrTxReleased(unsigned buffer) { return 1u << (8u * buffer + 2u); }
inline constexpr std::uint32_t kSrTxComplete(unsigned buffer) { return 1u << (8u * buffer + 3u); }
// TFI / RFS
inline constexpr unsigned kFrameDlcShift = 16;
inline constexpr std::uint32_t kFrameRtr = 1u << 30;
inline constexpr std::uint32_t kFrameExtended = 1u << 31;
// AFMR
inline constexpr std::uint32_t kAfmrOff = 1u << 0;     // AccOff: no message received
inline constexpr std::uint32_t kAfmrBypass = 1u << 1;  // AccBP: every message received
// BTR
inline constexpr unsigned kBtrSjwShift = 14;
inline constexpr unsigned kBtrTseg1Shift = 16;
inline constexpr unsigned kBtrTseg2Shift = 20;
}  // namespace can

}  // namespace wimu::bsp::lpc1768
