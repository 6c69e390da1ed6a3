# A creature traced from its own alpha: no vertex typed by hand. The cage (24 vertices, 4 px
# clear of the drawing) is traced when the scene is used, so editing creature.png re-fits it.
# It squashes, stretches and turns on its feet over 48 frames.
morphox: 1
image: creature.png
cage: {trace: {margin: 4, vertices: 24}}
coordinates:
  method: mean-value
  exterior: clear
timeline:
  fps: 24
  frames: 1-48
  keys:
    - frame: 1
      pose: rest
      ease: ease-in-out
    - frame: 10    # squash, standing on the bottom of the body
      pose: {scale: {by: [1.18, 0.82], pivot: [160, 290]}}
      ease: ease-out
    - frame: 18    # stretch, springing up
      pose: {scale: {by: [0.9, 1.12], pivot: [160, 290]}}
      ease: ease-in-out
    - frame: 24
      pose: rest
      ease: ease-in-out
    - frame: 36    # a turn: lean 12 degrees and back
      pose: {rotate: {degrees: 12, pivot: [160, 290]}}
      ease: ease-in-out
    - frame: 48
      pose: rest
output:
  path: out/creature.####.png
