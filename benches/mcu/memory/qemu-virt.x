/* QEMU virt (RISC-V), with -bios none: the hart starts at 0x80000000 in machine mode, in DRAM
   (128 MiB by default). The firmware is linked there: code and constants in the first 4 MiB,
   data, stack and bss in the next 4 MiB. */
MEMORY
{
  FLASH : ORIGIN = 0x80000000, LENGTH = 4M
  RAM : ORIGIN = 0x80400000, LENGTH = 4M
}

REGION_ALIAS("REGION_TEXT", FLASH);
REGION_ALIAS("REGION_RODATA", FLASH);
REGION_ALIAS("REGION_DATA", RAM);
REGION_ALIAS("REGION_BSS", RAM);
REGION_ALIAS("REGION_HEAP", RAM);
REGION_ALIAS("REGION_STACK", RAM);
