# An L shape stretched into a rectangle (the seed's second figure): the reflex corner's
# neighbours move out to the missing corner, and mean value coordinates fill it in.
morphox: 1
image: l.png
cage: [[36, 36], [114, 36], [114, 146], [220, 146], [220, 220], [36, 220]]
coordinates:
  method: mean-value
  exterior: clear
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
