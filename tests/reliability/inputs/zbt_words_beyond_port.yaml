ip:
  zbt:
    words: 524288
