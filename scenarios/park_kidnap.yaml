# Outdoor park, kidnap: the robot maps the main road in both directions, then is put
# at random free spots (random headings) on that road or beside it (within 5 m of
# the mapping path: the 7 m road and its shoulders), where it works and was mapped.
# The maps know nothing of the rest of the park, so a spot there is no test of
# relocalization, with or without the add-on. Points and objects
# (cars, trucks, trees; a detector that reaches 20 m before misses grow) seed the 3D
# NDT localizer; the baseline seeds it like a robot without the add-on (last known
# pose, then the map origin).
name: park_kidnap
scene: ../scenes/park.yaml
rig: rigs/outdoor.yaml
seed: 3
features: both
top_k: 3
primary_localizer:
  type: 3d
  voxel_sizes_m: [6, 3, 1.5, 0.75]
  min_inlier_ratio: 0.6
  max_correction_m: 5
mapping:
  path: [[-60, -1.5], [60, -1.5], [60, 1.5], [-60, 1.5]]
  speed_mps: 1.5
  frame_rate_hz: 1
  lighting: day
detector: {miss_start_distance_m: 20, miss_per_m: 0.02}
relocalization:
  kidnap: {count: 12, clearance_m: 1.0, max_path_distance_m: 5}
  lighting: day
thresholds:
  - {metric: success_gain_over_baseline, comparator: ">", limit: 0.0}
