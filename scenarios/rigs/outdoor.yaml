# An outdoor robot (industrial park lanes): a forward camera at 1.2 m looking along
# x_B and a 32-beam spinning 3D LiDAR on the roof (-25..15 deg, 0.2 deg azimuth
# steps = 32 x 1800 rays, 0.5-100 m). Layout: sim/rig/rig_config.hpp.
description: forward camera and a 32-beam 3D LiDAR (outdoor robot)
cameras:
  - name: forward
    camera_info: cameras/vga_525.yaml
    X_BC: {xyz: [0.30, 0.0, 1.20], rpy_deg: [-90.0, 0.0, -90.0]}
    far_m: 300.0
lidars:
  - name: lidar3d
    X_BL: {xyz: [0.0, 0.0, 1.80], rpy_deg: [0.0, 0.0, 0.0]}
    multi_beam:
      ring_count: 32
      min_elevation_deg: -25.0
      max_elevation_deg: 15.0
      azimuth_step_deg: 0.2
      min_range_m: 0.5
      max_range_m: 100.0
    noise: {range_sigma_m: 0.02, dropout_probability: 0.0}
