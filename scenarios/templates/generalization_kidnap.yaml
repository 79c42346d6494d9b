# Template of the generalization study (ci/generalization.sh, docs/scenarios.md
# "Generalization"): kidnaps in a generated scene nobody tuned the add-on for. The study
# sets `scene` to each file `vireloc scene generate` wrote (--set scene=...); the shipped
# office stands in here only so the file loads and runs alone. It lives in templates/ so
# ci/regression.sh (scenarios/*.yaml) does not run it as part of the suite.
#
# Settings fixed before the study ran (only run times on other seeds were looked at) and
# not changed after:
# - mapping: the coverage planner's sweep (lanes 4 m apart), so the robot maps whatever
#   layout it is given without anyone placing waypoints for it. Among desks and racks the
#   sweep weaves: 680-930 m on a generated office and warehouse (seed 12 of each). 1 m/s
#   and 1.5 frames a second keep mapping near 2 min on this machine: half office_kidnap's
#   frames per metre, three times garage_coverage's; an object seen along 7 m of the
#   route still gets the ~10 observations it needs.
# - kidnaps: 24 random free spots and headings, at most 2 m from the mapping path (the
#   area the robot works in and was mapped; with 4 m lanes that is all of it).
# - features: both. A robot with a detector runs both pipelines (office_kidnap and
#   garage_coverage do), and the question is what such a robot gets on plain walls;
#   summary.json keeps each pipeline's shares, so the table can say which one carried.
# - top_k 10, the LiDAR localizer and the detector as office_kidnap.
# - no thresholds: a study reports its numbers, it does not gate on them.
name: generalization_kidnap
scene: ../../scenes/office.yaml
rig: ../rigs/forward_upward.yaml
seed: 1
features: both
top_k: 10
primary_localizer: {type: 2d, search_window_m: 5, search_window_deg: 30, min_score: 0.55}
mapping:
  path: {planner: coverage, spacing_m: 4, inflation_m: 0.4}
  speed_mps: 1.0
  frame_rate_hz: 1.5
  lighting: day
relocalization:
  kidnap: {count: 24, clearance_m: 0.5, max_path_distance_m: 2.0}
  lighting: day
detector: {box_noise_px: 1.5, miss_rate: 0.03, false_positive_rate: 0.05}
