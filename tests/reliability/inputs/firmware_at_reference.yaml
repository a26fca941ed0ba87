platform:
  cpu:
    firmware: elf_rv64.elf
