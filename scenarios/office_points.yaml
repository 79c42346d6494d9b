# Office, point features, relocalization path 0.8 m beside the mapping path, same lighting.
name: office_points
scene: ../scenes/office.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: points
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: [[-10, 0], [5, 0], [-10, 0]]
  speed_mps: 0.5
  frame_rate_hz: 1
  lighting: day
relocalization:
  offset_m: 0.8
  attempts: 10
  lighting: day
thresholds:
  - {metric: success_rate, comparator: ">=", limit: 0.8}
  - {metric: shares.within_5m, comparator: ">=", limit: 0.9}
