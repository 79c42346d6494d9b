# The long corridor, kidnapped: mapped end to end in both directions (a lane each way,
# 0.4 m either side of the centre line), then the robot is put down at random free spots
# facing anywhere. Two parallel walls match a 2D scan anywhere along the corridor, so
# the LiDAR stage can accept a wrong stretch (or the corridor turned round); the doors,
# posters and recesses are what tell the stretches apart, and the visual check of every
# accepted pose uses them. Points and objects (plants, cabinets, doors).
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
  # Lost, the robot looks around before it asks: four views, turning 90 deg in place
  # between them (summary.json `single_view`: the same attempts with the last view alone).
  views: {count: 4, turn_deg: 90}
  lighting: day
thresholds:
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0}
  # Seeds 1-3 pooled: 3 of 90 wrong (95 % 0.01-0.09), success 68 of 90 = 0.76 (0.66-0.83)
  # against the whole-grid search's 65 of 90 with 21 of 90 wrong.
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01}
  - {metric: single_view.wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.033 measured (seed of this file; seeds 1-3 pooled 3 of 90, 95 % 0.01-0.09, success 42 of 90): one view, the accepted pose checked and aliases arbitrated; without the check 42 of 90 were wrong. Facing a wall, no camera has map points in view and a lone alias the LiDAR accepts cannot be judged (issue 19)"}
  - {metric: baseline_global_checked.wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.033 measured (seed of this file): the whole-grid search's one answer checked through the four views, against 0.30 unchecked at the same success (0.63); seeds 1-3 pooled 2 of 90 against 21 of 90 (issue 19)"}
