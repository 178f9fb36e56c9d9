/* LPC1768 memory map (UM10360 chapter 2). The boot ROM's IAP routines use the top 32 bytes of
 * local SRAM, so RAM stops 32 bytes short of 0x10008000 and the initial stack pointer sits
 * just below them. The stack is its own section at the top of RAM, sized deliberately, and the
 * link fails if data + bss + no-init would run into it. */
MEMORY
{
  /* Code stops at sector 14: sectors 14 and 15 (0xE000..0xFFFF) hold the settings
   * (bsp/lpc1768/board.hpp), sectors 16..29 (32 KiB each) are unused. */
  FLASH   (rx)  : ORIGIN = 0x00000000, LENGTH = 56K
  SETTINGS (r)  : ORIGIN = 0x0000E000, LENGTH = 8K
  RAM     (rwx) : ORIGIN = 0x10000000, LENGTH = 32K - 32
  AHBRAM0 (rwx) : ORIGIN = 0x2007C000, LENGTH = 16K
  AHBRAM1 (rwx) : ORIGIN = 0x20080000, LENGTH = 16K
}

WIMU_STACK_SIZE = DEFINED(WIMU_STACK_SIZE) ? WIMU_STACK_SIZE : 2048;

ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector ORIGIN(FLASH) :
  {
    KEEP(*(.isr_vector))
  } > FLASH

  /* Code that fits between the vector table and the CRP word. */
  .text_low :
  {
    *(.text.Reset_Handler)
    *(.text.Default_Handler)
  } > FLASH

  /* Code Read Protection word: the boot ROM reads 0x2FC. It is written deliberately by the
   * startup code (no CRP), never left to whatever code happens to land there. */
  .crp 0x000002FC :
  {
    KEEP(*(.crp))
  } > FLASH
  ASSERT(SIZEOF(.crp) == 4, "the CRP word at 0x2FC is missing")

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  /* Survives a reset (not zeroed by the startup code): fault records, reset reasons. */
  .noinit (NOLOAD) :
  {
    . = ALIGN(4);
    *(.noinit .noinit.*)
    . = ALIGN(4);
    __static_ram_end = .;
  } > RAM

  .stack ORIGIN(RAM) + LENGTH(RAM) - WIMU_STACK_SIZE (NOLOAD) :
  {
    __stack_limit = .;
    . = . + WIMU_STACK_SIZE;
    __stack_top = .;
  } > RAM
  ASSERT(__static_ram_end <= __stack_limit, "static RAM overlaps the reserved stack")
  ASSERT(__stack_top == 0x10007FE0, "stack top must sit just below the IAP RAM")

  /* The AHB banks are free for large buffers (DMA-capable); nothing is placed there yet. */
  .ahbram0 (NOLOAD) : { *(.ahbram0 .ahbram0.*) } > AHBRAM0
  .ahbram1 (NOLOAD) : { *(.ahbram1 .ahbram1.*) } > AHBRAM1

  /DISCARD/ : { *(.ARM.attributes.discard) }
}
