# A partial cage: the figure's arm leaves the Green cage through the open edge 2, and the map
# continues analytically through that edge, so the arm follows the edge without a seam.
morphox: 1
image: figure.png
cage: [[60, 40], [160, 40], [160, 100], [160, 140], [160, 220], [60, 220]]
coordinates:
  method: green
  green:
    open_edges: [2]
timeline:
  fps: 24
  frames: 1-24
  keys:
    - frame: 1
      pose: rest
    - frame: 12
      pose: [[60, 40], [160, 40], [166, 86], [172, 124], [160, 220], [60, 220]]
    - frame: 24
      pose: [[56, 44], [158, 36], [170, 70], [184, 106], [162, 218], [62, 222]]
output:
  path: out/figure.####.png
