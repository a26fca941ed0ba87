scene:
  camera:
    fov_y_deg: 180
