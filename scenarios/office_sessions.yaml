# Issue 18's multi-session mapping in the office: mapped on the tour, then mapped again
# twice along the same path with the SDK's Mapper continuing the saved map: first a
# revisit with nothing changed (few keyframes should be added), then a day on which
# 30 % of the chairs were moved 0.7 m. Relocalization runs that day, kidnapped near the
# mapping path, against the map after every session and against the first session's map
# (summary.json `first_session_map`).
name: office_sessions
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
sessions:
  - {name: revisit_unchanged}
  - name: chairs_moved
    scene_changes: [{label: chair, fraction: 0.3, action: move, move_m: [0.7, 0]}]
relocalization:
  kidnap: {count: 16, clearance_m: 0.5, max_path_distance_m: 1.5}
  lighting: day
  scene_changes: [{label: chair, fraction: 0.3, action: move, move_m: [0.7, 0]}]
detector: {box_noise_px: 1.5, miss_rate: 0.03, false_positive_rate: 0.05}
thresholds:
  # The robot's safety, whatever the map: never a wrong pose believed.
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01}
