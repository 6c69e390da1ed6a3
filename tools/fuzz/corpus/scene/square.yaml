morphox: 1
image: a.png
cage: [[0, 0], [10, 0], [10, 10], [0, 10]]
timeline:
  frames: 1-2
  keys:
    - frame: 1
      pose: rest
    - frame: 2
      pose: {from: rest, rotate: {degrees: 30, pivot: [5, 5]}}
output: {path: o.####.png}
