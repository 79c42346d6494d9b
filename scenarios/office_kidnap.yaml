# Kidnap test: the robot is put down at random free spots with random headings.
# The LiDAR localizer seeded the way a robot without the add-on would be (last
# known pose, then the map origin) against the same localizer seeded by the add-on.
# The robot may be put down anywhere, facing anywhere, so mapping tours the office's
# aisles (central, both desk aisles, both wall lanes, the east area and the gap
# between the desk blocks), in alternating x directions plus north-south legs:
# the first version mapped only the central 15 x 4 m strip, and kidnaps outside it had
# no keyframe near them. top_k 10: with keyframes all over the office the repeated
# ceiling lamps and desks put look-alike places at the top of the ranking more often,
# and the LiDAR check is what tells them apart (cheap next to a failed attempt).
name: office_kidnap
scene: ../scenes/office.yaml
rig: rigs/forward_upward.yaml
seed: 3
features: both
top_k: 10
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  # Waypoints from `vireloc plan <this run's lidar_map.yaml> --mode keypoints
  # --robot-radius 0.4` through the aisles' key points, simplified (0.08 m): fixed
  # waypoints, because OMPL on the coarser survey grid fails the narrow north lane
  # for some seeds.
  path: [[-10.5, 0], [5, 0], [6.12, -2], [6.43, -3.08], [6, -5.25], [-11, -5.25],
         [-11.22, -7.14], [-11.06, -7.8], [-10.5, -8.5], [10.5, -8.5], [8, -5.5], [8, 3.2],
         [6.66, 3.76], [6, 5.25], [-11, 5.25], [-11.41, 6.69], [-11, 8.6], [-1.2, 8.6],
         [-1.2, -8.5]]
  speed_mps: 1.0
  frame_rate_hz: 3  # objects need >= 10 observations each to be reconstructed
  lighting: day
relocalization:
  kidnap: {count: 20, clearance_m: 0.5}
  lighting: day
detector: {box_noise_px: 1.5, miss_rate: 0.03, false_positive_rate: 0.05}
thresholds:
  # Against what a LiDAR-only robot really does (the whole grid, every heading), not the
  # last-pose seeding (its row stays in the summary): at least as successful, and never
  # a wrong pose believed.
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0,
     expected_failure: "-0.25 measured (seed of this file, SLAM drift model and realistic detector on): the add-on 0.75 (15 of 20) with its guesses ordered by credibility (0.65, 13 of 20, by the merge rule), the whole-grid search 1.00; on seeds 1-3 pooled 40 of 60 = 0.67 (95 % 0.54-0.77) by credibility, 43 of 60 = 0.72 (0.59-0.81) by the merge rule, against 60 of 60 (0.94-1.00), no wrong accepts by either; per attempt 271 ms against 180 ms p50. The office's walls and furniture make its 2D scan distinctive enough for a global search; the add-on misses where the right place ranks beyond top_k (issue 19)"}
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01}
