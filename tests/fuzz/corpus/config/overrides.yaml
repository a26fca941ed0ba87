scene:
  frames: 2
ÿplatform.number_format=doubleÿscene.camera={eye: [0, 0, 5]}ÿscene.frames=x