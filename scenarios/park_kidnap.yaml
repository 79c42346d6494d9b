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
  # Against what a LiDAR-only robot really does: NDT from a lattice of seeds over the
  # whole cloud (4 m, every 30 deg; the 16 best by coarse score registered), not only the
  # last-pose seeding above: at least as successful, and never a wrong pose believed.
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0,
     expected_failure: "-0.42 measured (seed of this file): the add-on 0.08 (1 of 12), the global search 0.50 (6 of 12); seeds 2-3 pooled 2 of 24 = 0.08 (95 % 0.02-0.26) against 13 of 24 = 0.54 (0.35-0.72), no wrong accepts by either; per attempt 13 ms against 5.4 s p50. Kidnapped at any heading beside a road mapped only along it, the cameras often see what no keyframe saw (5 of 12 attempts have no guess at all), and guesses 40-47 deg off in heading are beyond NDT's reach; multi-view relocalization and metric point guesses (issue 19) are the method changes it needs"}
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01}
