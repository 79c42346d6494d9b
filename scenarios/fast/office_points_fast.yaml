# Fast ctest scenario: a short stretch of the office aisle, few frames, few attempts.
name: office_points_fast
scene: ../../scenes/office.yaml
rig: ../rigs/forward_upward.yaml
seed: 5
features: points
top_k: 3
mapping:
  path: [[-6, 0], [2, 0]]
  speed_mps: 1.0
  frame_rate_hz: 1
  lighting: day
relocalization:
  offset_m: 0.5
  attempts: 4
  lighting: day
thresholds:
  - {metric: shares.within_5m, comparator: ">=", limit: 0.75}
  - {metric: success_rate, comparator: ">=", limit: 0.5}
