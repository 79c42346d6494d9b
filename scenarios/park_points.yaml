# Outdoor park, point features, 3D LiDAR + NDT primary localizer. Mapping drives the
# main road, then up the east road; relocalization follows a path 2.4 m to the left
# of it (the paper's middle offset), same daylight.
name: park_points
scene: ../scenes/park.yaml
rig: rigs/outdoor.yaml
seed: 1
features: points
top_k: 5
primary_localizer:
  type: 3d
  voxel_sizes_m: [6, 3, 1.5, 0.75]
  min_inlier_ratio: 0.6
  max_correction_m: 5
  iterations_per_level: 8
  map_voxel_size_m: 0.25
mapping:
  path: [[-60, -1.5], [33.5, -1.5], [33.5, 50]]
  speed_mps: 1.5
  frame_rate_hz: 1
  lighting: day
relocalization:
  offset_m: 2.4
  attempts: 20
  lighting: day
thresholds:
  - {metric: shares.within_5m, comparator: ">=", limit: 0.8}
  - {metric: success_rate, comparator: ">=", limit: 0.7}
