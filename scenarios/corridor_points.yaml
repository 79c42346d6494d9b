# The long corridor, point features, same lighting: the robot relocalizes close to
# its mapping route (0.3 m beside it). The paper: high accuracy in confined areas.
# Acceptance: >= 95 % of top guesses within 5 m, >= 90 % succeed after the LiDAR stage.
name: corridor_points
scene: ../scenes/corridor.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: points
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: [[-18, 0], [18, 0]]
  speed_mps: 0.5
  frame_rate_hz: 1
  lighting: day
relocalization:
  offset_m: 0.3
  attempts: 20
  lighting: day
thresholds:
  - {metric: shares.within_5m, comparator: ">=", limit: 0.95}
  - {metric: success_rate, comparator: ">=", limit: 0.9}
