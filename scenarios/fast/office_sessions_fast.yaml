# Fast ctest scenario: mapping sessions (issue 18). A short stretch of the office aisle
# mapped, mapped again unchanged, then again with 30 % of the chairs moved 0.7 m.
name: office_sessions_fast
scene: ../../scenes/office.yaml
rig: ../rigs/forward_upward.yaml
seed: 7
features: both
top_k: 3
mapping:
  path: [[-6, 0], [2, 0], [-6, 0]]
  speed_mps: 1.0
  frame_rate_hz: 2
  lighting: day
sessions:
  - {name: revisit_unchanged}
  - name: chairs_moved
    scene_changes: [{label: chair, fraction: 0.3, action: move, move_m: [0.7, 0]}]
relocalization:
  offset_m: 0.5
  attempts: 4
  lighting: day
  scene_changes: [{label: chair, fraction: 0.3, action: move, move_m: [0.7, 0]}]
