// LPC17xx system control block (UM10360 chapter 3/4, base 0x400FC000): flash accelerator,
// PLL0, power control, clock dividers, reset source. Only the registers this board uses are
// named; the gaps are reserved words so every offset matches the manual.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp::lpc1768 {

struct SystemControlRegisters {
  volatile std::uint32_t flashcfg;        // 0x000
  std::uint32_t reserved0[31];
  volatile std::uint32_t pll0con;         // 0x080
  volatile std::uint32_t pll0cfg;         // 0x084
  volatile std::uint32_t pll0stat;        // 0x088
  volatile std::uint32_t pll0feed;        // 0x08C
  std::uint32_t reserved1[4];
  volatile std::uint32_t pll1con;         // 0x0A0
  volatile std::uint32_t pll1cfg;         // 0x0A4
  volatile std::uint32_t pll1stat;        // 0x0A8
  volatile std::uint32_t pll1feed;        // 0x0AC
  std::uint32_t reserved2[4];
  volatile std::uint32_t pcon;            // 0x0C0
  volatile std::uint32_t pconp;           // 0x0C4
  std::uint32_t reserved3[15];
  volatile std::uint32_t cclkcfg;         // 0x104
  volatile std::uint32_t usbclkcfg;       // 0x108
  volatile std::uint32_t clksrcsel;       // 0x10C
  volatile std::uint32_t cansleepclr;     // 0x110
  volatile std::uint32_t canwakeflags;    // 0x114
  std::uint32_t reserved4[10];
  volatile std::uint32_t extint;          // 0x140
  std::uint32_t reserved5;
  volatile std::uint32_t extmode;         // 0x148
  volatile std::uint32_t extpolar;        // 0x14C
  std::uint32_t reserved6[12];
  volatile std::uint32_t rsid;            // 0x180
  std::uint32_t reserved7[7];
  volatile std::uint32_t scs;             // 0x1A0
  std::uint32_t reserved8;
  volatile std::uint32_t pclksel0;        // 0x1A8
  volatile std::uint32_t pclksel1;        // 0x1AC
};
static_assert(offsetof(SystemControlRegisters, pll0con) == 0x080);
static_assert(offsetof(SystemControlRegisters, pconp) == 0x0C4);
static_assert(offsetof(SystemControlRegisters, cclkcfg) == 0x104);
static_assert(offsetof(SystemControlRegisters, clksrcsel) == 0x10C);
static_assert(offsetof(SystemControlRegisters, rsid) == 0x180);
static_assert(offsetof(SystemControlRegisters, scs) == 0x1A0);
static_assert(offsetof(SystemControlRegisters, pclksel1) == 0x1AC);

namespace sc {
// PLL0CON / PLL0STAT
inline constexpr std::uint32_t kPll0ConEnable = 1u << 0;
inline constexpr std::uint32_t kPll0ConConnect = 1u << 1;
inline constexpr std::uint32_t kPll0StatEnabled = 1u << 24;
inline constexpr std::uint32_t kPll0StatConnected = 1u << 25;
inline constexpr std::uint32_t kPll0StatLocked = 1u << 26;
// SCS: main oscillator enable / ready; OSCRANGE (bit 4) stays 0 for 1..20 MHz crystals.
inline constexpr std::uint32_t kScsOscRangeHigh = 1u << 4;
inline constexpr std::uint32_t kScsOscEnable = 1u << 5;
inline constexpr std::uint32_t kScsOscReady = 1u << 6;
inline constexpr std::uint32_t kClkSrcMainOscillator = 1u;
// FLASHCFG: FLASHTIM in bits 15:12; bits 11:0 must keep their reset value 0x03A.
inline constexpr std::uint32_t kFlashCfgFixedBits = 0x03Au;
// RSID
inline constexpr std::uint32_t kRsidPowerOn = 1u << 0;
inline constexpr std::uint32_t kRsidExternal = 1u << 1;
inline constexpr std::uint32_t kRsidWatchdog = 1u << 2;
inline constexpr std::uint32_t kRsidBrownOut = 1u << 3;
// PCONP bits (UM10360 table 46)
inline constexpr std::uint32_t kPconpTimer0 = 1u << 1;
inline constexpr std::uint32_t kPconpTimer1 = 1u << 2;
inline constexpr std::uint32_t kPconpUart0 = 1u << 3;
inline constexpr std::uint32_t kPconpUart1 = 1u << 4;
inline constexpr std::uint32_t kPconpI2c0 = 1u << 7;
inline constexpr std::uint32_t kPconpCan1 = 1u << 13;
inline constexpr std::uint32_t kPconpCan2 = 1u << 14;
inline constexpr std::uint32_t kPconpGpio = 1u << 15;
inline constexpr std::uint32_t kPconpI2c1 = 1u << 19;
inline constexpr std::uint32_t kPconpTimer2 = 1u << 22;
inline constexpr std::uint32_t kPconpTimer3 = 1u << 23;
inline constexpr std::uint32_t kPconpUart2 = 1u << 24;
inline constexpr std::uint32_t kPconpUart3 = 1u << 25;
inline constexpr std::uint32_t kPconpI2c2 = 1u << 26;
}  // namespace sc

}  // namespace wimu::bsp::lpc1768
