// LPC1768 main: until the application is wired in, the unit boots and sleeps between
// interrupts (none are enabled, so it parks in WFI; a debugger finds it there).
int main() {
  for (;;) {
    __asm volatile("wfi");
  }
}
