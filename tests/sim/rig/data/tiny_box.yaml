# A 6 x 4 m room with a 2.5 m ceiling and 0.1 m walls centred on the outline, so the
# inner faces are at x = +-2.95 m and y = +-1.95 m: the rig tests check ranges and
# depths against these numbers.
name: tiny_box
outdoor: false
materials:
  plain: {color_rgb: [0.8, 0.8, 0.8]}
floors:
  - {polygon_m: [[-3, -2], [3, -2], [3, 2], [-3, 2]], material: plain}
ceilings:
  - {polygon_m: [[-3, -2], [3, -2], [3, 2], [-3, 2]], z_m: 2.5, material: plain}
walls:
  - {points_m: [[-3, -2], [3, -2], [3, 2], [-3, 2]], closed: true, height_m: 2.5, thickness_m: 0.1, material: plain}
