# Kidnap test: the robot is put down at random free spots with random headings.
# The LiDAR localizer seeded the way a robot without the add-on would be (last
# known pose, then the map origin) against the same localizer seeded by the add-on.
name: office_kidnap
scene: ../scenes/office.yaml
rig: rigs/forward_upward.yaml
seed: 3
features: both
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: [[-10, 0], [5, 0], [5, 2], [-10, 2], [-10, -2], [5, -2]]
  speed_mps: 0.5
  frame_rate_hz: 3  # objects need >= 10 observations each to be reconstructed
  lighting: day
relocalization:
  kidnap: {count: 20, clearance_m: 0.5}
  lighting: day
detector: {box_noise_px: 1.5, miss_rate: 0.03, false_positive_rate: 0.05}
thresholds:
  - {metric: success_gain_over_baseline, comparator: ">=", limit: 0.3}
