ip:
  input:
    fifo_depth: "16"
