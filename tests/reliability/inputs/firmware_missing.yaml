platform:
  fidelity: lt
  cpu:
    firmware: no_such_firmware.elf
