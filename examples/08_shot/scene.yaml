# A shot: a plate and three parts, each its own image with its own cage. The body hops across
# the plate, squashing and stretching; the head and the arm ride on it (`parent: body`), so they
# squash with it and still move on their own: the head tilts, the arm swings. Halfway through
# the arm comes in front of the body (`order`), and at the end it fades out (`opacity`).
# Rendered to EXR with each layer's own RGBA (`layers`) and an ID matte (`cryptomatte`).
morphox: 1
canvas: {size: [640, 360], background: [0, 0, 0, 1]}
timeline: {fps: 24, frames: 1-48}
layers:
  - name: plate                    # no cage: a static image
    image: plate.png
  - name: arm
    image: arm.png
    parent: body                   # its offset is in the body's source pixels
    offset: [70, 92]               # the shoulder, near the body's middle
    cage: [[0, 0], [128, 0], [128, 32], [0, 32]]
    keys:
      - {frame: 1, pose: rest, ease: ease-in-out}
      - {frame: 24, pose: {rotate: {degrees: 35, pivot: [8, 16]}}, ease: ease-in-out}
      - {frame: 48, pose: {rotate: {degrees: -20, pivot: [8, 16]}}}
    opacity: [{frame: 36, value: 1}, {frame: 48, value: 0}]
  - name: body
    image: body.png
    offset: [{frame: 1, value: [120, 150]}, {frame: 48, value: [380, 150]}]
    cage: {trace: {margin: 4, vertices: 16}}
    keys:
      - {frame: 1, pose: rest, ease: ease-in-out}
      - {frame: 12, pose: {scale: {by: [1.2, 0.8], pivot: [80, 200]}}, ease: ease-out}
      - {frame: 20, pose: {scale: {by: [0.9, 1.12], pivot: [80, 200]}}, ease: ease-in-out}
      - {frame: 28, pose: rest, ease: ease-in-out}
      - {frame: 40, pose: {scale: {by: [1.1, 0.9], pivot: [80, 200]}}, ease: ease-in-out}
      - {frame: 48, pose: rest}
  - name: head
    image: head.png
    parent: body
    offset: [30, -70]
    cage: {trace: {margin: 3, vertices: 12}}
    keys:
      - {frame: 1, pose: rest, ease: ease-in-out}
      - {frame: 24, pose: {rotate: {degrees: -15, pivot: [50, 95]}}, ease: ease-in-out}
      - {frame: 48, pose: {rotate: {degrees: 10, pivot: [50, 95]}}}
order:                             # back to front
  - {frame: 1, layers: [plate, arm, body, head]}
  - {frame: 24, layers: [plate, body, head, arm]}
output:
  path: out/shot.####.exr
  passes: [rgba, layers, cryptomatte]
