/* MPS2 AN386 (Cortex-M4F) memory map, as QEMU's mps2-an386 models it:
 * ZBT SSRAM1 at 0x00000000 holds code and the vector table (VTOR = 0 at
 * reset), ZBT SSRAM2/3 at 0x20000000 holds data and the stack. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)
STACK_SIZE = 16K;

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE

  /* Unwind tables of libgcc/newlib objects (the project itself has none). */
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE

  /* Runs in RAM, loaded in CODE: Reset_Handler copies it (the .got of
   * -fPIC objects, if any, travels with it). */
  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    *(.got .got.*)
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

  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  ASSERT(__bss_end + STACK_SIZE <= __stack_top, "RAM overflow: no room for the stack")
}
