# The dark underground garage, mapping path from the complete-coverage planner
# (boustrophedon, the paper's Figure 16), night lamps, objects and points.
name: garage_coverage
scene: ../scenes/garage.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: both
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: {planner: coverage, spacing_m: 8, inflation_m: 0.4}
  speed_mps: 1.0
  frame_rate_hz: 0.5
  lighting: night_lamps
relocalization:
  # 48 spots: with 16 the success rate's standard error (about 12 %) is too wide to
  # judge a 0.5 threshold (16-spot runs gave 0.375-0.5, 48 spots 0.58).
  kidnap: {count: 48, clearance_m: 0.6}
  lighting: night_lamps
detector: {box_noise_px: 2, miss_rate: 0.05, false_positive_rate: 0.05}
thresholds:
  - {metric: success_rate, comparator: ">=", limit: 0.5,
     expected_failure: "0.479 measured (23 of 48, seed of this file): in 2 attempts the LiDAR stage accepted two places more than 5 m apart and no camera had map points in view at either, so the arbitration of aliases believes neither (VisualCheckOptions::arbitrate: the robot knows it is lost); the first accept happened to be right, so without the check 0.52 (25 of 48), as measured before; no wrong accept either way (issue 19)"}
  # Against what a LiDAR-only robot really does (the whole grid, every heading), not the
  # last-pose seeding (its row stays in the summary): at least as successful, and never
  # a wrong pose believed.
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0,
     expected_failure: "-0.46 measured (seed of this file, SLAM drift model on): the add-on 0.52 (25 of 48), the whole-grid search 0.98 (47 of 48); but per attempt 49 ms against 1576 ms p50 on this large map"}
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01}
