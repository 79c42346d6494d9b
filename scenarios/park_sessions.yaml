# Issue 18's outdoor case after the paper (Fig. 8/9): the park mapped in the morning,
# then, two weeks later, in the evening light with 40 % of the cars parked 3 m further
# on, a second session along the same road keeps the map current (Mapper::Open).
# Relocalization that evening, 2.4 m beside the road, runs against the map with the
# second session (the run's numbers) and against the morning's map alone (summary.json
# `first_session_map`): with and without incremental mapping.
name: park_sessions
scene: ../scenes/park.yaml
rig: rigs/outdoor.yaml
seed: 1
features: both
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
  frame_rate_hz: 3  # objects (cars) need >= 10 observations each
  lighting: {preset: day, sun_elevation_deg: 20, sun_azimuth_deg: 90}
sessions:
  - name: two_weeks_later
    lighting: evening
    scene_changes: [{label: car, fraction: 0.4, action: move, move_m: [3, 0]}]
# The outdoor detector of park_kidnap: it reaches 20 m before misses grow.
detector: {miss_start_distance_m: 20, miss_per_m: 0.02}
relocalization:
  offset_m: 2.4
  attempts: 20
  lighting: evening
  scene_changes: [{label: car, fraction: 0.4, action: move, move_m: [3, 0]}]
thresholds:
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01}
