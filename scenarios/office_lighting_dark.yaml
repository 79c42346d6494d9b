# Lighting study, relocalization in "dark" after mapping in "day" (the paper's
# Figure 13). Compare with office_lighting_day.yaml: the paper has a dark
# relocalization hurt points more than objects; this sensor model measures the
# opposite (docs/scenarios.md, Sweeps: compare points.* and objects.* of the two
# summaries; `vireloc sweep --vary relocalization.lighting=day,dark` does both at once).
name: office_lighting_dark
scene: ../scenes/office.yaml
rig: rigs/forward_upward.yaml
seed: 1
features: both
top_k: 5
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: [[-10, 0], [5, 0], [-10, 0]]
  speed_mps: 0.5
  frame_rate_hz: 3  # objects need >= 10 observations each to be reconstructed
  lighting: day
relocalization:
  offset_m: 0.8
  attempts: 16
  lighting: dark
detector: {box_noise_px: 1.5, miss_rate: 0.03, false_positive_rate: 0.05}
thresholds:
  - {metric: shares.within_5m_10deg, comparator: ">=", limit: 0.5}
