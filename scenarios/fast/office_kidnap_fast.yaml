# Fast ctest scenario: kidnap with points and objects, tiny mapping path.
name: office_kidnap_fast
scene: ../../scenes/office.yaml
rig: ../rigs/forward_upward.yaml
seed: 7
features: both
top_k: 3
mapping:
  path: [[-6, 0], [2, 0], [-6, 0]]
  speed_mps: 1.0
  frame_rate_hz: 1
  lighting: day
relocalization:
  kidnap: {count: 4, clearance_m: 0.5}
  lighting: day
