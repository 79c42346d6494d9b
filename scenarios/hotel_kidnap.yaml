# The hotel floor, kidnapped (issue 19): eight identical rooms each side of a corridor
# (scenes/hotel.yaml). Mapped along the corridor both ways and into every room; then the
# robot is put down at random free spots, facing anywhere. A 2D scan in one room fits
# every room of its side, and one in the corridor fits the corridor a room further on:
# the LiDAR-only search (the whole grid, every heading) accepts such aliases. The
# pictures above the beds and between the doors differ, and the visual check of every
# accepted pose (VisualCheckOptions) is what refuses the aliases: summary.json gives the
# add-on with and without it (`visual_check.unchecked_*`) and the global search with and
# without it (`baseline_global_checked`, `baseline_global`).
name: hotel_kidnap
scene: ../scenes/hotel.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: both
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  # Along the corridor 0.35 m south of its axis going east, into each south room (through
  # the doorway to the foot of the bed and back), then the same on the north side going
  # west.
  path: [[-13.9, -0.35], [-13.65, -0.35], [-13.65, -1.9], [-12.5, -2.7], [-13.65, -1.9],
         [-13.65, -0.35], [-10.05, -0.35], [-10.05, -1.9], [-8.9, -2.7], [-10.05, -1.9],
         [-10.05, -0.35], [-6.45, -0.35], [-6.45, -1.9], [-5.3, -2.7], [-6.45, -1.9],
         [-6.45, -0.35], [-2.85, -0.35], [-2.85, -1.9], [-1.7, -2.7], [-2.85, -1.9], [-2.85,
         -0.35], [0.75, -0.35], [0.75, -1.9], [1.9, -2.7], [0.75, -1.9], [0.75, -0.35],
         [4.35, -0.35], [4.35, -1.9], [5.5, -2.7], [4.35, -1.9], [4.35, -0.35], [7.95,
         -0.35], [7.95, -1.9], [9.1, -2.7], [7.95, -1.9], [7.95, -0.35], [11.55, -0.35],
         [11.55, -1.9], [12.7, -2.7], [11.55, -1.9], [11.55, -0.35], [13.9, -0.35], [13.9,
         0.35], [11.55, 0.35], [11.55, 1.9], [12.7, 2.7], [11.55, 1.9], [11.55, 0.35],
         [7.95, 0.35], [7.95, 1.9], [9.1, 2.7], [7.95, 1.9], [7.95, 0.35], [4.35, 0.35],
         [4.35, 1.9], [5.5, 2.7], [4.35, 1.9], [4.35, 0.35], [0.75, 0.35], [0.75, 1.9],
         [1.9, 2.7], [0.75, 1.9], [0.75, 0.35], [-2.85, 0.35], [-2.85, 1.9], [-1.7, 2.7],
         [-2.85, 1.9], [-2.85, 0.35], [-6.45, 0.35], [-6.45, 1.9], [-5.3, 2.7], [-6.45,
         1.9], [-6.45, 0.35], [-10.05, 0.35], [-10.05, 1.9], [-8.9, 2.7], [-10.05, 1.9],
         [-10.05, 0.35], [-13.65, 0.35], [-13.65, 1.9], [-12.5, 2.7], [-13.65, 1.9],
         [-13.65, 0.35], [-13.9, 0.35]]
  speed_mps: 0.5
  frame_rate_hz: 2
  lighting: day
relocalization:
  kidnap: {count: 30, clearance_m: 0.35}
  lighting: day
thresholds:
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.23 measured (seed of this file) with the visual check, 0.27 without it; seeds 1-3 pooled 17 of 90 = 0.19 (95 % 0.12-0.28) with, 21 of 90 = 0.23 without, success 21 of 90 = 0.23 either way. The add-on's own guesses point at the wrong room as often as the LiDAR (top guess p50 14.7 m): the rooms' furniture is the same everywhere, the one picture above the bed is a small part of the view, so a wrong room agrees with the map nearly as well as the right one, and 7 of 30 final poses had no camera with map points in view (issue 19)"}
  - {metric: baseline_global_checked.wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.47 measured (seed of this file): the whole-grid search accepts an alias 3.6-25 m off in 0.60 of the kidnaps (the rooms repeat every 3.6 m), the check refuses a fifth of them; seeds 1-3 pooled 36 of 90 = 0.40 wrong with the check, 48 of 90 = 0.53 without, success 31 of 90 = 0.34 with against 38 of 90 = 0.42 without (it also refuses right poses here: a room seen from where no keyframe looked) (issue 19)"}
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0,
     expected_failure: "-0.10 measured (seed of this file): the add-on 0.23, the global search 0.33; seeds 1-3 pooled 21 of 90 = 0.23 against 38 of 90 = 0.42 (issue 19)"}
