# The camera ablation's rig (issue 18): the forward camera and the 2D LiDAR of
# forward_upward.yaml, mounted identically, without the upward camera. Running a
# scenario with `--set rig=.../forward_only.yaml` beside its own forward + upward rig
# measures what the upward camera adds (docs/scenarios.md, "Camera ablation").
description: forward camera and a 2D LiDAR (indoor robot), no upward camera
cameras:
  - name: forward
    camera_info: cameras/vga_525.yaml
    X_BC: {xyz: [0.20, 0.0, 1.00], rpy_deg: [-90.0, 0.0, -90.0]}
lidars:
  - name: lidar2d
    X_BL: {xyz: [0.25, 0.0, 0.30], rpy_deg: [0.0, 0.0, 0.0]}
    planar: {fov_deg: 360.0, step_deg: 0.25, min_range_m: 0.1, max_range_m: 30.0}
    noise: {range_sigma_m: 0.01, dropout_probability: 0.0}
