# The office with the relocalization path 2.4 m beside the mapping path (the paper's
# Figure 10 middle case), points and objects both. In the paper point guesses are
# recorded keyframe poses, whose error cannot fall much below the 2.4 m gap; here they
# are solved by PnP against the map points where enough qualify (metric point guesses,
# docs/scenarios.md), object guesses by P3P on the reconstructed ellipsoids.
# Acceptance (issue 19): points' median guess error <= 0.3 m, objects' <= 0.6 m.
name: office_offset_2_4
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
  offset_m: 2.4
  attempts: 16
  lighting: day
detector: {box_noise_px: 1.5, miss_rate: 0.03, false_positive_rate: 0.05}
thresholds:
  - {metric: objects.guess_error_m.p50, comparator: "<=", limit: 0.6,
     expected_failure: "5.66 m measured (seed 1; 1.02 m with the near-perfect detector before issue 17): with box error that grows with size and occlusion and labels confused within their group, single-image object relocalization among rows of like desks ranks a wrong place first in most attempts; multi-view relocalization (issue 19) is the method change it needs"}
  - {metric: points.guess_error_m.p50, comparator: "<=", limit: 0.3,
     expected_failure: "1.68 m measured (seed 1; 2.41 m with keyframe poses only): 6 of 16 top guesses within 0.5 m and 5 deg (none before); a forward camera driving the aisle triangulates few points ahead of it precisely, and where PnP finds fewer than 50 inliers the keyframe pose stays"}
