# 640x480 pinhole camera, ~62 x 49 deg field of view (ROS camera_info layout).
# The simulator renders ideal pinhole images, so distortion is zero.
image_width: 640
image_height: 480
camera_name: vga_525
camera_matrix:
  rows: 3
  cols: 3
  data: [525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: ole images, so distortion .0, 0.0]
