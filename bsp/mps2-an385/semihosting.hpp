// ARM semihosting (the "Angel" interface) as QEMU implements it with
// `-semihosting-config enable=on,target=native`: a BKPT 0xAB traps into the emulator, which
// does the operation on the host. The image uses it for three things a real board does not
// need: ending the run with an exit status, a diagnostic line on QEMU's stderr, and reading the
// run's command line (`-semihosting-config ...,arg=...`), which selects what the run does.
// Without a debugger or emulator attached the BKPT is a fault, so only the mps2-an385 image
// links this.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wimu::bsp::mps2 {

// Exit statuses of the emulated image (QEMU returns them as its own exit status).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;        // the run's own check failed
inline constexpr int kExitUsage = 2;          // unreadable or unknown command line
inline constexpr int kExitFault = 70;         // a fault handler ran (BSD EX_SOFTWARE)

// SYS_EXIT_EXTENDED (0x20) with ADP_Stopped_ApplicationExit: QEMU exits with `status`.
[[noreturn]] void semihosting_exit(int status);

// SYS_WRITE0 (0x04): a NUL-terminated string to QEMU's stderr (the host's debug console).
void semihosting_write0(const char* text);

// SYS_GET_CMDLINE (0x15): copies the NUL-terminated command line into `buffer`. False when the
// host refuses or it does not fit.
bool semihosting_command_line(char* buffer, std::size_t capacity);

}  // namespace wimu::bsp::mps2
