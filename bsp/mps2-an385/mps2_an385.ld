/* QEMU mps2-an385 memory map (hw/arm/mps2.c, AN385): ZBT SSRAM1, 4 MiB at 0x00000000, holds the
 * vector table and code (QEMU loads the ELF there; the core fetches the initial SP and PC from
 * address 0); ZBT SSRAM2/3, 4 MiB at 0x20000000, holds data, bss and the stack. Both are
 * ordinary RAM in QEMU, but the image is laid out like a flash part: .data is loaded into
 * SSRAM1 and copied by the reset handler, so the startup path is the one a real board runs. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

WIMU_STACK_SIZE = DEFINED(WIMU_STACK_SIZE) ? WIMU_STACK_SIZE : 16K;

ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector ORIGIN(CODE) :
  {
    KEEP(*(.isr_vector))
  } > CODE

  .text :
  {
    *(.text.Reset_Handler)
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
  } > CODE

  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > CODE

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > CODE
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

  .noinit (NOLOAD) :
  {
    . = ALIGN(4);
    *(.noinit .noinit.*)
    . = ALIGN(4);
    __static_ram_end = .;
  } > RAM

  /* newlib's sbrk is not linked (no heap); the symbol only marks where static RAM ends. */
  end = __static_ram_end;

  .stack ORIGIN(RAM) + LENGTH(RAM) - WIMU_STACK_SIZE (NOLOAD) :
  {
    __stack_limit = .;
    . = . + WIMU_STACK_SIZE;
    __stack_top = .;
  } > RAM
  ASSERT(__static_ram_end <= __stack_limit, "static RAM overlaps the reserved stack")
  ASSERT(__stack_top == 0x20400000, "stack top must be the end of SSRAM2/3")
}
