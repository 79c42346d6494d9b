# The office mapped on a tour through its main aisles (central aisle out and back,
# the wall aisles both sides, the cross aisles at both ends). The desk rows beside
# the central aisle are seen from that aisle only, down the rows and from one side,
# where a desk's depth extent is not observable: about two thirds of the objects
# come within 0.15 m (0.66 measured). office_objects_coverage.yaml drives between
# every two rows and reaches about 0.9. Issue 4's reconstruction line, objects seen
# in >= 15 frames within 0.15 m of the truth for >= 90 % of them
# (objects.reconstruction.within_share), is held here too.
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
  - {metric: objects.reconstruction.within_share, comparator: ">=", limit: 0.9}
  - {metric: success_gain_over_baseline, comparator: ">=", limit: 0.3}
