"""Ctrl-C: SIGINT to a process in a long prepare, a long render or a long write raises
KeyboardInterrupt there, promptly (prepare at its next check, a render within a band of rows,
write between frames), and other Python threads run meanwhile (the GIL is released)."""

import os
import signal
import subprocess
import sys
import threading
import time

import morphox
from conftest import EXAMPLES

STAR = EXAMPLES / "01_star_to_circle/scene.yaml"

CHILD = r"""
import sys, morphox
scene = morphox.load(sys.argv[1])
for override in sys.argv[3:]:
    key, value = override.split("=", 1)
    scene.set(key, value)
try:
    if sys.argv[2].startswith("prepare:"):  # prepare:CACHE_FOLDER
        scene.prepare(progress=lambda phase: print(phase, flush=True), cache=sys.argv[2][8:])
    elif sys.argv[2].startswith("render:"):  # render:FRAME, one frame
        shot = scene.prepare()
        print("rendering", flush=True)
        shot.render(int(sys.argv[2][7:]))
    else:
        shot = scene.prepare()
        print("prepared", flush=True)
        shot.write(path=sys.argv[2], progress=lambda f: print("frame", f["frame"], flush=True))
    print("finished", flush=True)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    sys.exit(130)
"""


def interrupt(when, *args):
    """Runs CHILD with args, sends SIGINT once it prints a line starting with `when`; returns
    (its lines, its exit code, seconds from the signal to its exit)."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    child = subprocess.Popen([sys.executable, "-c", CHILD, *map(str, args)],
                             stdout=subprocess.PIPE, text=True, env=env)
    lines = []
    sent = None
    for line in child.stdout:
        lines.append(line.strip())
        if sent is None and line.startswith(when):
            child.send_signal(signal.SIGINT)
            sent = time.monotonic()
    code = child.wait(timeout=60)
    assert sent is not None, lines
    return lines, code, time.monotonic() - sent


def test_sigint_stops_a_long_prepare(tmp_path):
    # A fine map tolerance: a mesh of some 80,000 vertices, about half a second or more to
    # build, before the coordinates; the coordinate cache is written only once they are done.
    cache = tmp_path / "cache"
    lines, code, seconds = interrupt("reading_image", STAR, f"prepare:{cache}",
                                     "coordinates.mesh={map_tolerance: 0.004}")
    assert lines[-1] == "KeyboardInterrupt" and code == 130, lines
    assert "done" not in lines and "finished" not in lines
    assert not cache.exists() or not any(cache.iterdir()), "prepare went on to the end"
    assert seconds < 5


def test_sigint_stops_a_long_write_within_a_second(tmp_path):
    # 48 frames of 16 motion-blur samples each: some seconds of rendering on two cores.
    lines, code, seconds = interrupt("frame", STAR, tmp_path / "f.####.png",
                                     "output.motion_blur={samples: 16, shutter: 0.5}")
    assert lines[-1] == "KeyboardInterrupt" and code == 130, lines
    written = sorted(tmp_path.glob("f.*.png"))
    assert 1 <= len(written) < 48
    assert not list(tmp_path.glob("*tmp*")), "a temp file was left"
    assert seconds < 1.0, f"{seconds:.2f} s from SIGINT to exit"


def test_sigint_stops_a_long_render_of_one_frame_within_a_second():
    # 256 motion-blur samples of the inverse mapping: some ten seconds for the one frame.
    lines, code, seconds = interrupt("rendering", STAR, "render:24",
                                     "output.motion_blur={samples: 256, shutter: 0.5}",
                                     "coordinates.mapping=inverse")
    assert lines[-1] == "KeyboardInterrupt" and code == 130, lines
    assert "finished" not in lines
    assert seconds < 1.0, f"{seconds:.2f} s from SIGINT to exit"


def test_other_threads_run_during_a_long_render():
    scene = morphox.load(STAR)
    scene.set("output.motion_blur", "{samples: 64, shutter: 0.5}")  # 64 renders per frame
    shot = scene.prepare()
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    time.sleep(0.05)
    start = time.monotonic()
    shot.render(24)
    end = time.monotonic()
    stop.set()
    ticker.join()
    during = [t for t in ticks if start < t < end]
    assert end - start > 0.1, "the render was too short to tell"
    # The ticker wakes every millisecond or so while the render runs; with the GIL held it
    # could not run at all.
    assert len(during) > 0.2 * (end - start) / 0.001, (len(during), end - start)


def test_an_exception_in_a_callback_stops_the_work_and_is_raised(tmp_path):
    scene = morphox.load(STAR)
    phases = []

    def stop_at_the_mesh(phase):
        phases.append(phase)
        if phase == "building_mesh":
            raise RuntimeError("enough")

    scene.set("coordinates.mesh", "{map_tolerance: 0.004}")  # phases long enough to see
    try:
        scene.prepare(progress=stop_at_the_mesh)
        raise AssertionError("prepare went on")
    except RuntimeError as error:
        assert str(error) == "enough"
    assert "done" not in phases
    scene = morphox.load(STAR)
    scene.set("output.motion_blur", "{samples: 4, shutter: 0.5}")  # a second or two of frames
    shot = scene.prepare()

    def stop_after_one(frame):
        raise ValueError(f"stop at {frame['frame']}")

    try:
        shot.write(path=str(tmp_path / "f.####.png"), progress=stop_after_one)
        raise AssertionError("write went on")
    except ValueError as error:
        assert str(error).startswith("stop at")
    assert len(list(tmp_path.glob("f.*.png"))) < 48
