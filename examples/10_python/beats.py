#!/usr/bin/env python3
"""Keys from data: the star of example 01 squashes on every beat of a beat track.

The timeline is built from a list of beat times (seconds, as a tempo map or an onset detector
gives them): a squash key on each beat, a release a few frames later. The frames are rendered
into numpy arrays to measure the squash, then written as PNGs. From the repository root, after
tools/setup.sh:

    PYTHONPATH=build/python /usr/bin/python3 examples/10_python/beats.py

writes examples/10_python/out/beat.0001.png ... beat.0048.png (docs/python.md walks through it).
"""

import pathlib
import sys

import numpy as np

import morphox

HERE = pathlib.Path(__file__).resolve().parent
STAR = HERE.parent / "01_star_to_circle" / "scene.yaml"
FPS = 24
BEATS = [0.0, 0.5, 0.75, 1.0, 1.5]  # seconds
SQUASH = [1.25, 0.8]  # x, y scale on a beat
RELEASE = 4  # frames from a beat back to rest


def beat_keys(beats, fps):
    """Pose keys: rest until the frame before each beat, a squash about the star's lowest point
    on the beat, back to rest RELEASE frames later (keys whose frame would not come after the
    previous key's are left out: a key's frame must increase)."""
    keys = []
    for i, t in enumerate(beats):
        hit = 1 + round(t * fps)
        lean = 8 if i % 2 == 0 else -8  # every other beat leans the other way
        squash = {"scale": {"by": SQUASH, "pivot": [256, 420]},
                  "rotate": {"degrees": lean, "pivot": [256, 420]}}
        for frame, pose, ease in [(hit - 1, "rest", "linear"), (hit, squash, "ease-out"),
                                  (hit + RELEASE, "rest", "ease-in-out")]:
            if frame >= 1 and (not keys or frame > keys[-1]["frame"]):
                keys.append({"frame": frame, "pose": pose, "ease": ease})
    return keys


def main():
    # The star's image, cage and coordinates from example 01 (its paths made absolute), with a
    # timeline of our own.
    scene_dict = morphox.load(STAR).to_dict()
    scene_dict["timeline"] = {"fps": FPS, "frames": "1-48", "keys": beat_keys(BEATS, FPS)}
    scene_dict["output"] = {"path": str(HERE / "out" / "beat.####.png")}
    try:
        scene = morphox.Scene.from_dict(scene_dict)
    except morphox.SceneError as error:
        print(error, file=sys.stderr)  # e.g. <dict>: error: timeline.keys[3].frame: ...
        return 2
    shot = scene.prepare()

    # In memory: the drawn star's height on each frame (rows where alpha covers half a pixel).
    heights = []
    for frame in shot.frames:
        alpha = shot.render(frame)[..., 3]
        rows = np.flatnonzero(alpha.max(axis=1) > 0.5)
        heights.append(rows[-1] - rows[0] + 1 if rows.size else 0)
    rest = heights[-1]
    squashed = [f for f, h in zip(shot.frames, heights) if h < 0.9 * rest]
    print(f"rest height {rest} px; squashed below 90 % on frames {squashed}")

    report = shot.write(overwrite=True)
    print(f"{report['rendered']} frames written to {scene.output_path} "
          f"in {report['seconds']:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
