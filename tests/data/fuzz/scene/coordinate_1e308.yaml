name: far
materials:
  grey: {color_rgb: [0.5, 0.5, 0.5]}
floors:
  - {polygon_m: [[-2, -2], [1e308, -2], [2, 2]], material: grey}
