#!/usr/bin/env python3
"""What shot.render(n) costs from Python against the C++ render it wraps, on the 1080p frame
of BM_ForwardFrame1080p (docs/performance.md F1: a 1920 x 1080 source, 32-vertex star, mean
value, exterior: deform, every vertex pushed up to 100 px, bilinear).

Both sides render the same prepared Shot in the same process, in alternating rounds:
  C++     morphox._time_render(shot, frame, n): n calls of morphox::Shot::render timed in C++
          around the call alone (the frame's Image destroyed after each);
  Python  n calls of `image = shot.render(frame); del image`, each timed with perf_counter:
          the pybind11 call, the GIL released and taken back, the frame's buffer handed to a
          numpy array through a capsule, and the array freed.
The figure is the median per call of each side over all rounds, and the median of the rounds'
ratios; the same on a 64 x 64 frame gives the fixed cost of a call in microseconds. Like the
morphox command and morphox_bench, the process keeps large freed blocks for reuse
(keep_large_allocations_for_reuse; --no-reuse measures without it). It also reports the prepare
once and N frames rendered from it: preparing is not repeated per frame.

    PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_render.py [--rounds 7] [--calls 15]
"""

import argparse
import math
import statistics
import tempfile
import time

import numpy as np

import morphox


def star(n=32):
    cage = []
    for k in range(n):
        a, r = 2 * math.pi * k / n, (380.0 if k % 2 else 520.0)
        cage.append([960 + 1.6 * r * math.cos(a), 540 + 0.95 * r * math.sin(a)])
    return cage


def non_affine(cage):
    return [[x + 100 * math.sin(1.7 * k + 0.3) * 0.7071, y + 100 * math.cos(2.3 * k + 1.1) * 0.7071]
            for k, (x, y) in enumerate(cage)]


def gradient(width=1920, height=1080):
    y, x = np.mgrid[0:height, 0:width]
    rgba = np.ones((height, width, 4), np.float32)
    rgba[..., 0] = x / width
    rgba[..., 1] = y / height
    rgba[..., 2] = (x // 16 + y // 16) % 2
    return rgba


def alternate(shot, frame, rounds, calls):
    """Per-call seconds of each side over alternating rounds, and each round's ratio of
    medians (Python / C++)."""
    cpp, python, ratios = [], [], []
    for r in range(rounds):
        sides = ["cpp", "python"] if r % 2 == 0 else ["python", "cpp"]
        round_median = {}
        for side in sides:
            if side == "cpp":
                times = morphox._time_render(shot, frame, calls)
            else:
                times = []
                for _ in range(calls):
                    t0 = time.perf_counter()
                    image = shot.render(frame)
                    del image
                    times.append(time.perf_counter() - t0)
            (cpp if side == "cpp" else python).extend(times)
            round_median[side] = statistics.median(times)
        ratios.append(round_median["python"] / round_median["cpp"])
    return cpp, python, ratios


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--calls", type=int, default=15, help="renders per side per round")
    parser.add_argument("--filter", default="bilinear")
    parser.add_argument("--no-reuse", action="store_true")
    args = parser.parse_args()
    if not args.no_reuse:
        morphox.keep_large_allocations_for_reuse()

    folder = tempfile.mkdtemp(prefix="morphox-bench-")
    image = f"{folder}/gradient.exr"
    morphox.write_frame(gradient(), image, depth="float")
    cage = star()
    scene = morphox.Scene.from_dict({
        "morphox": 1,
        "image": image,
        "cage": cage,
        "sampling": {"filter": args.filter},
        "timeline": {"keys": [{"frame": 1, "pose": "rest"},
                              {"frame": 48, "pose": non_affine(cage)}]},
    })
    start = time.perf_counter()
    shot = scene.prepare()
    prepare_seconds = time.perf_counter() - start
    frame = 48

    for _ in range(3):  # warm up both paths
        morphox._time_render(shot, frame, 1)
        image = shot.render(frame)
        del image

    cpp, python, ratios = alternate(shot, frame, args.rounds, args.calls)

    # The fixed cost of a call, on a frame too small to hide it: 64 x 64, a 4-vertex cage.
    small = f"{folder}/small.exr"
    morphox.write_frame(gradient(64, 64), small, depth="float")
    tiny = morphox.Scene.from_dict({
        "morphox": 1, "image": small, "cage": [[4, 4], [60, 4], [60, 60], [4, 60]],
        "sampling": {"filter": args.filter},
        "timeline": {"keys": [{"frame": 1, "pose": "rest"},
                              {"frame": 2, "pose": {"rotate": {"degrees": 10}}}]},
    }).prepare()
    tiny_cpp, tiny_python, _ = alternate(tiny, 2, args.rounds, 20 * args.calls)

    start = time.perf_counter()
    for f in shot.frames:
        image = shot.render(f)
    del image
    frames_seconds = time.perf_counter() - start

    print(f"1080p frame {frame}, {args.filter}, {args.rounds} rounds x {args.calls} calls per side"
          f"{', without allocation reuse' if args.no_reuse else ''}")
    print(f"  C++ Shot::render   median {1e3 * statistics.median(cpp):.2f} ms "
          f"(fastest {1e3 * min(cpp):.2f})")
    print(f"  Python shot.render median {1e3 * statistics.median(python):.2f} ms "
          f"(fastest {1e3 * min(python):.2f})")
    print(f"  ratio Python / C++: median of rounds {statistics.median(ratios):.3f} "
          f"(rounds {min(ratios):.3f} .. {max(ratios):.3f}); of the medians "
          f"{statistics.median(python) / statistics.median(cpp):.3f}")
    print(f"  64 x 64 frame: C++ {1e6 * statistics.median(tiny_cpp):.1f} us, Python "
          f"{1e6 * statistics.median(tiny_python):.1f} us a call (medians): "
          f"{1e6 * (statistics.median(tiny_python) - statistics.median(tiny_cpp)):.1f} us "
          f"for the call, the GIL and the array")
    print(f"  prepare once {prepare_seconds:.3f} s, then {len(shot.frames)} frames rendered from "
          f"it in {frames_seconds:.3f} s "
          f"({1e3 * frames_seconds / len(shot.frames):.2f} ms a frame)")


if __name__ == "__main__":
    main()
