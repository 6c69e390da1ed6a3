# The L of example 02 stretched into a rectangle with harmonic coordinates (the seed's §3):
# one FEM solve on the rest mesh before the first frame, then every frame costs what a
# mean-value frame costs. Outside the rest cage the image is transparent (exterior: clear).
morphox: 1
image: l.png
cage: [[36, 36], [114, 36], [114, 146], [220, 146], [220, 220], [36, 220]]
coordinates:
  method: harmonic
  mesh: {spacing: 8}
timeline:
  fps: 24
  frames: 1-24
  keys:
    - frame: 1
      pose: rest
    - frame: 24
      pose: [[36, 36], [128, 36], [220, 36], [220, 128], [220, 220], [36, 220]]
output:
  path: out/l.####.png
