# Issue 3's point-feature acceptance in the corridor: map along it, then
# revisit 0.3 m beside the mapping path with the heading turned 5 deg, same daylight.
# The top-1 keyframe's pose should lie within 1.0 m of the query pose for >= 90 %.
name: points_corridor_revisit
scene: ../scenes/corridor.yaml
rig: rigs/forward_upward.yaml
seed: 3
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
  heading_offset_deg: 5
  attempts: 20
  lighting: day
thresholds:
  - {metric: points.shares.within_1m, comparator: ">=", limit: 0.9}
  - {metric: success_rate, comparator: ">=", limit: 0.9}
