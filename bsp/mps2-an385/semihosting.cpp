#include "bsp/mps2-an385/semihosting.hpp"

namespace wimu::bsp::mps2 {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysGetCmdline = 0x15;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

// r0 = operation, r1 = parameter (a pointer to a block for most calls); result in r0. The
// "memory" clobber makes the compiler write the parameter block before the trap.
std::uint32_t semihosting_call(std::uint32_t operation, const void* parameter) {
  register std::uint32_t r0 __asm("r0") = operation;
  register const void* r1 __asm("r1") = parameter;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void semihosting_exit(int status) {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(status)};
  semihosting_call(kSysExitExtended, block);
  // Only reached without a semihosting host: park where a debugger finds it.
  for (;;) {
    __asm volatile("bkpt 0x00");
  }
}

void semihosting_write0(const char* text) { semihosting_call(kSysWrite0, text); }

bool semihosting_command_line(char* buffer, std::size_t capacity) {
  if (capacity == 0) {
    return false;
  }
  std::uint32_t block[2] = {reinterpret_cast<std::uint32_t>(buffer),
                            static_cast<std::uint32_t>(capacity)};
  const std::uint32_t result = semihosting_call(kSysGetCmdline, block);
  if (result != 0 || block[1] >= capacity) {
    buffer[0] = '\0';
    return false;
  }
  buffer[block[1]] = '\0';
  return true;
}

}  // namespace wimu::bsp::mps2
