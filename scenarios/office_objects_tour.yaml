# The office mapped on a tour through its main aisles (central aisle out and back,
# the wall aisles both sides, the cross aisles at both ends). Issue 4's
# reconstruction line, objects seen in >= 15 frames within 0.15 m of the truth for
# >= 90 % of them (objects.reconstruction.within_share), is held here too, and fails:
# 43 of 59 (0.73). Half of the 16 misses are desks of the rows, seen only from the
# aisles, down the rows: 5 sit 0.16-0.24 m off along the row, 3 are 0.9-1.3 m off;
# then 4 small chairs behind desks, 2 cabinets at 0.2 m, the whiteboard at 0.5 m and
# one plant not mapped. The cabinets
# along the walls, seen over only 8-60 deg of directions, are within 0.05 m: how far
# apart the views are (view_span_deg in summary.json) is not what decides it.
# office_objects_coverage.yaml drives between every two rows: 0.97-0.99.
name: office_objects_tour
scene: ../scenes/office.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: both
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: [[-10, 0], [6.2, 0], [6.2, 8.4], [-11, 8.4], [-11, -8.4], [6.2, -8.4], [6.2, 0], [-10, 0]]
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
     expected_failure: "0.42 measured (25 of 59, seed 1, with the SLAM drift model and the realistic detector; 0.73 before both): this path sees the desk rows beside the central aisle from one side only, so the SLAM pose error (p50 3 cm, max 9 cm) enters the depth of every fit; office_objects_coverage, mapped along the coverage sweep, reaches 0.87"}
  # Against what a LiDAR-only robot really does (the whole grid, every heading), not the
  # last-pose seeding (its row stays in the summary): at least as successful, and never
  # a wrong pose believed.
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0,
     expected_failure: "-0.50 measured (seed of this file): the add-on 0.50 (6 of 12) with its guesses ordered by credibility, 0.58 (7 of 12) by the merge rule (credibility.order false), the whole-grid search 1.00; the visual check refused one right pose (0 of the 25 points its nearest keyframe predicted found: a view the keyframes 1-3 m away do not share), 0.67 (8 of 12) without it; per attempt 458 ms against 233 ms p50 (the localizer is handed every seed: VisualCheckOptions::arbitrate)"}
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01}
