# The hotel floor, kidnapped (issue 19): eight identical rooms each side of a corridor
# (scenes/hotel.yaml). Mapped along the corridor both ways and into every room; then the
# robot is put down at random free spots, facing anywhere. A 2D scan in one room fits
# every room of its side, and one in the corridor fits the corridor a room further on:
# the LiDAR-only search (the whole grid, every heading) accepts such aliases. The
# pictures above the, [7.95, -0.35], [11.55, -0.35],
         [11.55, -1.9], [12.7, -2.7], [11.55, -1.9], [11.55, -0.35], [13.9, -0.35], [13.9,
         0.35], [11.55, 0.35], [11.55, 1.9], [12.7, 2.7], [11.55, 1.9], [11.55, 0.35],
         [7.95, 0.35], [7.95, 1.9], [9.1, 2.7], [7.95, 1.9], [7.95, 0.35], [4.35, 0.35],
         [4.35, 1.9], [5.5, 2.7], [4.35, 1.9], [4.35, 0.35], [0.75, 0.35], [0.75, 1.9],
         [1.9, 2.7], [0.75, 1.9], [0.75, 0.35], [-2.85, 0.35], [-2.85, 1.9], [-1.7, 2.7],
         [-2.85, 1.9], [-2.85, 0.35], [-6.45, 0.35], [-6.45, 1.9], [-5.3, 2.7], [-6.45,
         1.9], [-6.45, 0.35], [-10.05, 0.35], [-10.05, 1.9], [-8.9, 2.7], [-10.05, 1.9],
         [-10.05, 0.35], [-13.65, 0.35], [-13.65, 1.9], [-12.5, 2.7], [-13.65, 1.9],
         [-13.65, 0.35], [-13.9, 0.35]]
  speed_mps: 0.5
  frame_rate_hz: 2
  lighting: day
relocalization:
  kidnap: {count: 30, clearance_m: 0.35}
  # Lost, the robot looks around before it asks: four views, turning 90 deg in place
  # between them (summary.json `single_view`: the same attempts with the last view alone).
  views: {count: 4, turn_deg: 90}
  lighting: day
thresholds:
  - {metric: wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.067 measured (seed of this file); seeds 1-3 pooled 11 of 90 = 0.12 (95 % 0.07-0.21) with the visual check and the arbitration of aliases, 31 of 90 = 0.34 without (what the LiDAR stage accepted first); success 41 of 90 = 0.46 with, 52 of 90 without. The rooms' furniture is the same everywhere and the picture above the bed a small part of a view: a wrong room can fit the images as well as the right one, and where the map holds no view from the robot's place (one spur into each room) neither can be told (issue 19)"}
  - {metric: single_view.wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.133 measured (seed of this file); seeds 1-3 pooled 7 of 90 = 0.08 (0.04-0.15), success 19 of 90 = 0.21: one view finds the right room less often (issue 19)"}
  - {metric: baseline_global_checked.wrong_accept_rate, comparator: "<=", limit: 0.01,
     expected_failure: "0.133 measured (seed of this file): the whole-grid search accepts an alias 3.6-25 m off in 0.60 of the kidnaps (the rooms repeat every 3.6 m); checked through the four views, seeds 1-3 pooled 8 of 90 = 0.09 wrong against 48 of 90 = 0.53 unchecked, success 34 of 90 against 38 of 90 (issue 19)"}
  - {metric: success_gain_over_global_search, comparator: ">=", limit: 0.0}
