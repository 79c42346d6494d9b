# Fast ctest scenario: the 3D LiDAR + NDT path end to end on a stretch of the park's
# main road (points, 2.4 m offset, few frames, few attempts).
name: park_points_fast
scene: ../../scenes/park.yaml
rig: ../rigs/outdoor.yaml
seed: 5
features: points
top_k: 3
primary_localizer: {type: 3d, voxel_sizes_m: [6, 3, 1.5, 0.75]}
mapping:
  path: [[-30, -1.5], [10, -1.5]]
  speed_mps: 2.0
  frame_rate_hz: 1
  lighting: day
relocalization:
  offset_m: 2.4
  attempts: 4
  lighting: day
thresholds:
  - {metric: shares.within_5m, comparator: ">=", limit: 0.75}
  - {metric: success_rate, comparator: ">=", limit: 0.5}
