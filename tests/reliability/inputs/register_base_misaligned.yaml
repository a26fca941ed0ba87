platform:
  register_base: 0x80000002
