# The office mapped along the coverage planner's sweep: lanes 3.5 m apart across the
# desk rows, weaving around the furniture, so desks, chairs and cabinets are passed
# within a few metres and seen from several sides, not only down the aisles as on
# office_objects_tour. Issue 4's reconstruction line:
# objects seen in >= 15 frames should lie within 0.15 m of the truth for >= 90 % of
# them (objects.reconstruction.within_share). Measured 76/78, 77/78 and 77/79 on
# seeds 1, 2 and 3 (0.97-0.99) with the map built at true poses and the near-perfect
# detector; 68/78 with the SLAM drift model and the realistic detector (seed 1).
# A 373 m route: 2-3.5 min.
name: office_objects_coverage
scene: ../scenes/office.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: both
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  # Lanes 3.5 m apart: every object is passed within about 2 m of a lane.
  path: {planner: coverage, spacing_m: 3.5, inflation_m: 0.4}
  speed_mps: 0.5
  frame_rate_hz: 3  # objects need >= 10 observations each to be reconstructed
  lighting: day
relocalization:
  # Kidnaps anywhere in the office, where the whole-office object map is the point.
  kidnap: {count: 12, clearance_m: 0.5}
  lighting: day
detector: {box_noise_px: 1.5, miss_rate: 0.03, false_positive_rate: 0.05}
thresholds:
  - {metric: objects.reconstruction.within_share, comparator: ">=", limit: 0.9,
     expected_failure: "0.87 measured (68 of 78, seed 1, SLAM drift model and realistic detector: pose error p50 4 cm, max 17 cm; box error growing with size and occlusion): 0.97-0.99 before both"}
  # Against what a LiDAR-only robot really does (the whole grid, every heading), not the
  # last-pose seeding (its row stays in the summary): at least as successful, and never
  # a wrong pose believed.
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0,
     expected_failure: "-0.17 measured (seed of this file, SLAM drift model on): the add-on 0.42 (5 of 12), the whole-grid search 0.58 (7 of 12); per attempt 163 ms against 303 ms p50. Both lose to the map, most likely: the stand-in occupancy grid (hit 0.7, miss 0.4) thins walls that the coverage lanes pass many times with cm-level pose inconsistency"}
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01}
