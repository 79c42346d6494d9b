# The long corridor, kidnapped: mapped end to end in both directions (a lane each way,
# 0.4 m either side of the centre line), then the robot is put down at random free spots
# facing anywhere. Two parallel walls match a 2D scan anywhere along the corridor, so
# the LiDAR stage can accept a wrong stretch; the doors, posters and recesses are what
# tell the stretches apart. Points and objects (plants, cabinets, doors).
name: corridor_kidnap
scene: ../scenes/corridor.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: both
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: [[-18.5, -0.4], [18.5, -0.4], [18.5, 0.4], [-18.5, 0.4]]
  speed_mps: 0.5
  frame_rate_hz: 2
  lighting: day
relocalization:
  kidnap: {count: 30, clearance_m: 0.4}
  lighting: day
thresholds:
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0,
     expected_failure: "-0.13 measured (seed of this file): the add-on 0.50 (15 of 30), the whole-grid search 0.63; seeds 1-3 pooled 43 of 90 = 0.48 (95 % 0.38-0.58) against 65 of 90 = 0.72 (0.62-0.80). Kidnapped at any heading in a 2.5 m corridor mapped along its axis, the forward camera often faces a wall no keyframe saw (issue 19: multi-view relocalization)"}
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.40 measured (seed of this file) with the visual check, 0.57 without it (visual_check.unchecked_wrong_accept_rate); seeds 1-3 pooled 33 of 90 = 0.37 with, 42 of 90 = 0.47 without. Every wrong accept left was a pose the check could not judge (no camera with 20 map points in view from there); `visual_check: strict` refuses those too: 2 of 90 wrong, success 35 of 90 (issue 19)"}
  - {metric: baseline_global_checked.wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.17 measured (seed of this file): the global search's answers checked, against 0.30 unchecked at the same success (0.63); seeds 1-3 pooled 13 of 90 = 0.14 against 21 of 90 = 0.23 (issue 19)"}
