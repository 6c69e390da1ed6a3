# A textured star, progressively deformed into a circle over 48 frames (the seed's figure).
# The cage follows the star's outline, each of its ten edges split into four, so that the
# last frame reads as a circle.
morphox: 1
image: star.png
cage: [
  [256, 55], [268.49, 88.06], [280.98, 121.12], [293.47, 154.18],
  [305.96, 187.23], [341.26, 188.9], [376.56, 190.56], [411.86, 192.22],
  [447.16, 193.89], [419.58, 215.98], [392, 238.08], [364.42, 260.17],
  [336.84, 282.27], [346.17, 316.35], [355.49, 350.44], [364.82, 384.53],
  [374.14, 418.61], [344.61, 399.21], [315.07, 379.81], [285.54, 360.4],
  [256, 341], [226.46, 360.4], [196.93, 379.81], [167.39, 399.21],
  [137.86, 418.61], [147.18, 384.53], [156.51, 350.44], [165.83, 316.35],
  [175.16, 282.27], [147.58, 260.17], [120, 238.08], [92.42, 215.98],
  [64.84, 193.89], [100.14, 192.22], [135.44, 190.56], [170.74, 188.9],
  [206.04, 187.23], [218.53, 154.18], [231.02, 121.12], [243.51, 88.06]
]
coordinates:
  method: mean-value
  exterior: clear
timeline:
  fps: 24
  frames: 1-48
  interpolation: linear
  keys:
    - frame: 1
      pose: rest
    - frame: 48
      pose:
        from: rest
        circle: {center: [256, 256], radius: 170}
output:
  path: out/star.####.png
  depth: 8
