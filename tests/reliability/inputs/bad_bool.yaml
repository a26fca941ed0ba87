display:
  double_buffer: maybe
