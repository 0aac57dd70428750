/* QEMU -M virt with -bios none: execution starts at the base of RAM (0x80000000), where
   .text.init (src/platform/riscv.rs's _start) is placed. RAM starts zeroed, so .bss needs no
   clearing; the ELF loader puts .data in place. */
ENTRY(_start)
MEMORY
{
  RAM : ORIGIN = 0x80000000, LENGTH = 16M
}
SECTIONS
{
  .text : { *(.text.init) *(.text .text.*) } > RAM
  .rodata : ALIGN(8) { *(.srodata .srodata.*) *(.rodata .rodata.*) } > RAM
  .data : ALIGN(8) { *(.sdata .sdata.*) *(.data .data.*) } > RAM
  .bss (NOLOAD) : ALIGN(8) { *(.sbss .sbss.*) *(.bss .bss.*) *(COMMON) } > RAM
  . = ALIGN(16);
  . = . + 64K;
  _stack_top = .;
  /DISCARD/ : { *(.eh_frame .eh_frame_hdr) }
}
