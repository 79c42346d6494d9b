# The L-shaped hall, mapping path planned through key points on the LiDAR grid map
# (the paper's Figure 14): one counter-clockwise round.
name: hall_keypoints
scene: ../scenes/hall.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: points
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: {planner: keypoints, keypoints_file: paths/hall_keypoints.json, inflation_m: 0.4}
  speed_mps: 0.6
  frame_rate_hz: 1
  lighting: day
relocalization:
  offset_m: 0.8
  attempts: 16
  lighting: day
thresholds:
  - {metric: shares.within_5m, comparator: ">=", limit: 0.8}
  - {metric: success_rate, comparator: ">=", limit: 0.7}
