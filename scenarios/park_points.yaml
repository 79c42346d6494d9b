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
  - {metric: success_rate, comparator: ">=", limit: 0.7,
     expected_failure: "0.50 measured (seed 1, SLAM drift model on: pose error p50 0.10 m, max 0.36 m); seeds 1-5 pooled 65 of 100 = 0.65 (95 % 0.55-0.74), 0.50-0.80 per seed, no wrong accepts; 79 % of the top guesses lie within 5 m. On seed 1: 0.75 without drift, 0.70 with drift and no loop closures (error max 1.29 m), so the spread between seeds is as large as the drift's effect and the cause is not settled"}
