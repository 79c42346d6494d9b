# The paper's multi-camera setting on an indoor robot: a forward camera at about
# human eye level looking along the base's x axis, an upward camera looking at the
# ceiling and the upper walls (75 deg above the horizon), and the robot's 2D
# LiDAR (360 deg, 0.25 deg steps, 0.1-30 m). Layout: sim/rig/rig_config.hpp.
# Camera frames are OpenCV's (x right, y down, z optical axis): rpy_deg
# [-90, 0, -90] looks along +x_B; roll -90 + t tilts the view up by t degrees.
description: forward + upward camera pair and a 2D LiDAR (indoor robot)
cameras:
  - name: forward
    camera_info: cameras/vga_525.yaml
    X_BC: {xyz: [0.20, 0.0, 1.00], rpy_deg: [-90.0, 0.0, -90.0]}
  - name: upward
    camera_info: cameras/vga_525.yaml
    X_BC: {xyz: [0.10, 0.0, 1.10], rpy_deg: [-15.0, 0.0, -90.0]}
lidars:
  - name: lidar2d
    X_BL: {xyz: [0.25, 0.0, 0.30], rpy_deg: [0.0, 0.0, 0.0]}
    planar: {fov_deg: 360.0, step_deg: 0.25, min_range_m: 0.1, max_range_m: 30.0}
    noise: {range_sigma_m: 0.01, dropout_probability: 0.0}
