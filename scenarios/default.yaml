# The default job (ci/demo.sh): the open-plan office, point and object features
# merged, a relocalization path 0.8 m beside the mapping path, same daylight.
name: default_office_points_objects
scene: ../scenes/office.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: both
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  # Down the central aisle and back, so every object is seen from both sides.
  path: [[-10, 0], [5, 0], [-10, 0]]
  speed_mps: 0.5
  frame_rate_hz: 3  # objects need >= 10 observations each to be reconstructed
  lighting: day
relocalization:
  offset_m: 0.8
  attempts: 12
  lighting: day
detector: {box_noise_px: 1.5, miss_rate: 0.03, false_positive_rate: 0.05}
thresholds:
  - {metric: success_rate, comparator: ">=", limit: 0.8}
  - {metric: shares.within_5m, comparator: ">=", limit: 0.9}
