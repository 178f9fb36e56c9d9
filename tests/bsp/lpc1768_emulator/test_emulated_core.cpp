// The emulated board's core model on hand-assembled Thumb programs: exception entry and
// return (the frame, EXC_RETURN, the registers restored), WFI with interrupts masked, and the
// failures that name the PC and the address.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bsp/lpc1768/emulator/board.hpp"

namespace wimu::lpc1768emu {
namespace {

constexpr std::uint32_t kStackTop = 0x10001000u;
constexpr std::uint32_t kResult = 0x10000000u;    // where the programs store what they saw
constexpr std::uint32_t kCode = 0x100u;
constexpr std::uint32_t kHandler = 0x180u;
constexpr std::uint32_t kLiterals = 0x200u;
constexpr int kTimer0Vector = 16 + 1;

// A flash image under construction: halfwords at addresses, literal words in a pool.
class Program {
 public:
  Program() : flash_(0x400, 0xFF) {
    word(0x0, kStackTop);
    word(0x4, kCode | 1u);
    word(4u * kTimer0Vector, kHandler | 1u);
  }
  void word(std::uint32_t address, std::uint32_t value) {
    for (std::uint32_t i = 0; i < 4; ++i) flash_[address + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
  // Appends `hw` at `at` and moves `at` on.
  void emit(std::uint32_t& at, std::uint16_t hw) {
    flash_[at] = static_cast<std::uint8_t>(hw);
    flash_[at + 1] = static_cast<std::uint8_t>(hw >> 8);
    at += 2;
  }
  // ldr rt, [pc, #imm] loading `value` from the literal pool.
  void load(std::uint32_t& at, unsigned rt, std::uint32_t value) {
    const std::uint32_t lit = kLiterals + 4u * literals_++;
    word(lit, value);
    const std::uint32_t base = (at + 4u) & ~3u;
    emit(at, static_cast<std::uint16_t>(0x4800u | rt << 8 | (lit - base) / 4u));
  }
  [[nodiscard]] ElfImage image() const {
    ElfImage img;
    img.segments.push_back({0, true, flash_});
    return img;
  }

 private:
  std::vector<std::uint8_t> flash_;
  std::uint32_t literals_ = 0;
};

std::uint16_t movs(unsigned rd, unsigned imm) { return static_cast<std::uint16_t>(0x2000u | rd << 8 | imm); }
std::uint16_t str(unsigned rt, unsigned rn, unsigned word_offset) {
  return static_cast<std::uint16_t>(0x6000u | word_offset << 6 | rn << 3 | rt);
}
std::uint16_t mov_from_high(unsigned rd, unsigned rm) { return static_cast<std::uint16_t>(0x4600u | rm << 3 | rd); }
constexpr std::uint16_t kBxLr = 0x4770;
constexpr std::uint16_t kSpin = 0xE7FE;
constexpr std::uint16_t kBranchToNext = 0xE7FF;
constexpr std::uint16_t kCpsidI = 0xB672;
constexpr std::uint16_t kCpsieI = 0xB662;
constexpr std::uint16_t kWfi = 0xBF30;

std::unique_ptr<Board> boot(const Program& p) {
  auto board = std::make_unique<Board>(BoardConfig{});
  board->set_flash(std::vector<std::uint8_t>(IapRom::kFlashBytes, 0xFF));
  board->load(p.image());
  board->power_on();
  return board;
}

// The handler stores r4, LR (EXC_RETURN) and SP, then clobbers r3 and returns.
void emit_handler(Program& p) {
  std::uint32_t at = kHandler;
  p.load(at, 3, kResult);
  p.emit(at, str(4, 3, 0));
  p.emit(at, mov_from_high(2, 14));  // mov r2, lr
  p.emit(at, str(2, 3, 1));
  p.emit(at, mov_from_high(2, 13));  // mov r2, sp
  p.emit(at, str(2, 3, 2));
  p.load(at, 2, 0x40004000u);        // TIMER0 IR: clear the match flag
  p.emit(at, movs(1, 0x3F));
  p.emit(at, str(1, 2, 0));
  p.emit(at, movs(3, 0));            // caller-saved and stacked: restored on return
  p.emit(at, kBxLr);
}

TEST(EmulatedCore, ExceptionFrameAndReturnRestoreTheInterruptedCode) {
  Program p;
  std::uint32_t at = kCode;
  p.load(at, 2, 0xE000E100u);  // ISER0
  p.emit(at, movs(1, 2));      // IRQ1 (TIMER0)
  p.emit(at, str(1, 2, 0));
  p.load(at, 3, kResult + 0x100u);
  p.emit(at, movs(4, 0x55));
  p.load(at, 2, 0xE000E200u);  // ISPR0: pend it now
  p.emit(at, str(1, 2, 0));
  // The model takes a newly pending interrupt at the next basic-block boundary (board.hpp):
  // a branch to the next instruction ends the block here.
  p.emit(at, kBranchToNext);
  p.emit(at, movs(5, 0x66));
  p.emit(at, str(5, 3, 0));    // through r3, which the handler clobbered
  p.emit(at, kSpin);
  emit_handler(p);
  auto board = boot(p);
  board->run_until(kPsPerSecond / 1000);
  EXPECT_EQ(board->peek32(kResult), 0x55u);                // the handler saw the caller's r4
  EXPECT_EQ(board->peek32(kResult + 4), 0xFFFFFFF9u);      // EXC_RETURN: thread mode, MSP
  EXPECT_EQ(board->peek32(kResult + 8), kStackTop - 32u);  // an 8-word frame on the stack
  EXPECT_EQ(board->peek32(kResult + 0x100u), 0x66u);       // r3 restored from the frame
  EXPECT_EQ(board->counters().exceptions_taken, 1u);
}

TEST(EmulatedCore, MaskedWfiWakesOnTheTimerAndTheHandlerRunsAfterCpsie) {
  Program p;
  std::uint32_t at = kCode;
  p.load(at, 2, 0xE000E100u);
  p.emit(at, movs(1, 2));
  p.emit(at, str(1, 2, 0));
  p.load(at, 2, 0x40004000u);  // TIMER0 (powered at reset, PCLK = 4 MHz IRC / 4 = 1 MHz)
  p.load(at, 1, 1000u);        // MR0 = 1000 ticks: 1 ms
  p.emit(at, str(1, 2, 6));
  p.emit(at, movs(1, 1));
  p.emit(at, str(1, 2, 5));    // MCR: interrupt on MR0
  p.emit(at, str(1, 2, 1));    // TCR: count
  p.emit(at, movs(4, 0x77));
  p.emit(at, kCpsidI);
  p.emit(at, kWfi);
  p.emit(at, kCpsieI);
  p.emit(at, kSpin);
  emit_handler(p);
  auto board = boot(p);
  board->run_until(kPsPerSecond / 2000);  // 0.5 ms: still asleep
  EXPECT_EQ(board->counters().exceptions_taken, 0u);
  board->run_until(2 * kPsPerSecond / 1000);
  EXPECT_EQ(board->peek32(kResult), 0x77u);
  EXPECT_EQ(board->counters().exceptions_taken, 1u);
  // Asleep from the WFI until the 1 ms match: most of the first millisecond.
  EXPECT_GT(board->counters().sleeping_ps, 9 * kPsPerSecond / 10'000);
}

TEST(EmulatedCore, UnmappedAccessFailsNamingThePcAndTheAddress) {
  Program p;
  std::uint32_t at = kCode;
  p.load(at, 2, 0x60000000u);
  const std::uint32_t faulting = at;
  p.emit(at, 0x6810);  // ldr r0, [r2]
  p.emit(at, kSpin);
  auto board = boot(p);
  try {
    board->run_until(kPsPerSecond / 1000);
    FAIL() << "the run did not fail";
  } catch (const Failure& f) {
    EXPECT_EQ(f.address(), 0x60000000u);
    EXPECT_NE(std::string(f.what()).find("unmapped"), std::string::npos) << f.what();
    EXPECT_LE(f.pc(), faulting);
    EXPECT_GE(f.pc(), kCode);
  }
}

TEST(EmulatedCore, PeripheralWithItsPowerBitOffFails) {
  Program p;
  std::uint32_t at = kCode;
  p.load(at, 2, 0x400FC0C4u);  // PCONP
  p.emit(at, movs(1, 0));
  p.emit(at, str(1, 2, 0));    // everything off
  p.load(at, 2, 0x4000400Cu);  // TIMER0 PR
  p.emit(at, str(1, 2, 0));
  p.emit(at, kSpin);
  auto board = boot(p);
  try {
    board->run_until(kPsPerSecond / 1000);
    FAIL() << "the run did not fail";
  } catch (const Failure& f) {
    EXPECT_EQ(f.address(), 0x4000400Cu);
    EXPECT_NE(std::string(f.what()).find("PCONP"), std::string::npos) << f.what();
  }
}

}  // namespace
}  // namespace wimu::lpc1768emu
