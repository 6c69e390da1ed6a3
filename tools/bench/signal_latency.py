#!/usr/bin/env python3
"""How long morphox takes to exit after SIGTERM / SIGINT in each long step (docs/performance.md,
"Signals"; docs/reliability.md, "Interrupted and concurrent renders"): scenes large enough to
spend seconds in every step are written to a temp folder, each is run with `-v` (which prints
`morphox: at T s: STEP` as every step starts), the signal is sent some delays after a step has
started, and the time from the signal to the process's exit is measured, with its exit code,
whether the watchdog ended it (a call that polls nothing: CGAL's seed insertion, Eigen's
numeric factorization) and whether a temp file was left.

    tools/bench/signal_latency.py [--build build] [--runs 1] [--only SUBSTRING] [--keep DIR]

Prints one row per (case, step): the worst and the median latency over the delays and runs.
The scenes: the issue's 4K 1024-vertex Green scene, a 4K harmonic scene, a coordinate-form
table of 400 MB in the coordinate cache, 8K frames (16-bit PNG and half EXR), an 8192² traced
shape (`morphox cage` and a traced scene), a 20,000-vertex ellipse, a 2K video preview, and the
200,000-vertex ellipse (signalled while its scene is checked, which announces no step).
"""
import argparse, math, os, re, select, shutil, signal, statistics, struct, subprocess, sys
import tempfile, time, zlib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def write_png(path, width, height, row_bytes):
    """An 8-bit RGBA PNG whose row y is row_bytes(y) (width × 4 bytes)."""
    raw = bytearray()
    for y in range(height):
        raw += b"\x00" + row_bytes(y)

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" +
                chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(bytes(raw), 1)) + chunk(b"IEND", b""))


def pattern(width):
    """Rows of an opaque diagonal pattern."""
    tile = bytes([(x * 7) % 256 for x in range(64 * 4)])
    base = (tile * (width // 64 + 1))[: width * 4]
    return lambda y: base[(y % 64) * 4:] + base[: (y % 64) * 4]


def disc(size):
    """Rows of a wobbly opaque disc on a transparent square."""
    def row(y):
        dy = (y - size / 2) / (size * 0.45)
        if abs(dy) >= 1:
            return bytes(size * 4)
        half = int(size * 0.45 * math.sqrt(1 - dy * dy) * (1 + 0.02 * math.sin(y / 37.0)))
        x0, x1 = max(0, size // 2 - half), min(size, size // 2 + half)
        return bytes(x0 * 4) + b"\x80\x80\x80\xff" * (x1 - x0) + bytes((size - x1) * 4)
    return row


def ellipse(cx, cy, rx, ry, n, wobble=0.0):
    points = []
    for i in range(n):
        a = 2 * math.pi * i / n
        r = 1 + wobble * math.sin(7 * a)
        points.append("[%r, %r]" % (round(cx + rx * r * math.cos(a), 3),
                                    round(cy + ry * r * math.sin(a), 3)))
    return "[" + ", ".join(points) + "]"


def scene(folder, name, image, cage, coordinates="{}", last_pose="{from: rest, rotate: {degrees: 20}}",
          timeline="", output="out/f.####.png"):
    path = os.path.join(folder, name + ".yaml")
    with open(path, "w") as f:
        f.write("morphox: 1\nimage: %s\ncage: %s\ncoordinates: %s\ntimeline:\n  frames: 1-24\n%s"
                "  keys:\n    - {frame: 1, pose: rest}\n    - {frame: 24, pose: %s}\n"
                "output: {path: %s}\n" % (image, cage, coordinates,
                                          "  %s\n" % timeline if timeline else "", last_pose,
                                          output))
    return path


def write_scenes(folder):
    write_png(os.path.join(folder, "4k.png"), 3840, 2160, pattern(3840))
    write_png(os.path.join(folder, "8k.png"), 7680, 4320, pattern(7680))
    write_png(os.path.join(folder, "2k.png"), 2048, 1152, pattern(2048))
    write_png(os.path.join(folder, "small.png"), 600, 500, pattern(600))
    write_png(os.path.join(folder, "shape8k.png"), 8192, 8192, disc(8192))
    frame_cage = "[[0, 0], [7680, 0], [7680, 4320], [0, 4320]]"
    return {
        "green4k": scene(folder, "green4k", "4k.png", ellipse(1920, 1080, 1700, 950, 1024, 0.05),
                         "{method: green}",
                         "{from: rest, circle: {center: [1920, 1080], radius: 900}}"),
        "harmonic4k": scene(folder, "harmonic4k", "4k.png",
                            ellipse(1920, 1080, 1800, 1000, 64, 0.1),
                            "{method: harmonic, mesh: {spacing: 3}}"),
        "cached": scene(folder, "cached", "4k.png", ellipse(1920, 1080, 1800, 1000, 256, 0.05),
                        "{method: mean-value, mesh: {spacing: 6}}", timeline="interpolation: arap"),
        "frames8k_png": scene(folder, "frames8k_png", "8k.png", frame_cage,
                              last_pose="{from: rest, rotate: {degrees: 5}}",
                              output="out/f.####.png, depth: 16"),
        "frames8k_exr": scene(folder, "frames8k_exr", "8k.png", frame_cage,
                              last_pose="{from: rest, rotate: {degrees: 5}}",
                              output="out/f.####.exr, depth: half"),
        "trace8k": scene(folder, "trace8k", "shape8k.png", "{trace: {vertices: 16}}"),
        "ellipse20000": scene(folder, "ellipse20000", "small.png",
                              ellipse(300, 250, 280, 230, 20000), "{method: mean-value}"),
        "ellipse200000": scene(folder, "ellipse200000", "small.png",
                               ellipse(300, 250, 280, 230, 200000), "{method: mean-value}"),
        "preview2k": scene(folder, "preview2k", "2k.png", ellipse(1024, 576, 960, 540, 64, 0.05),
                           last_pose="{from: rest, circle: {center: [1024, 576], radius: 500}}"),
        "shape8k": os.path.join(folder, "shape8k.png"),
    }


def run_once(argv, trigger, delay, sig, cwd, env):
    """Starts argv, waits for a stderr/stdout line matching `trigger` (None: the start), sleeps
    `delay`, sends `sig`; returns (latency s, exit code, last step before the signal, watchdog?,
    reached?)."""
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, cwd=cwd, env=env)
    text = b""
    reached = trigger is None
    while not reached:
        ready, _, _ = select.select([p.stdout], [], [], 0.05)
        if ready:
            chunk = os.read(p.stdout.fileno(), 65536)
            if not chunk:
                break
            text += chunk
            reached = re.search(trigger.encode(), text) is not None
        elif p.poll() is not None:
            break
    if reached:
        time.sleep(delay)
        os.set_blocking(p.stdout.fileno(), False)
        try:
            text += os.read(p.stdout.fileno(), 1 << 20) or b""
        except BlockingIOError:
            pass
        os.set_blocking(p.stdout.fileno(), True)
    steps = re.findall(rb"morphox: at [0-9.]+ s: ([^\n]*)", text)
    if steps:
        step = steps[-1].decode()
    else:  # a command that prints no steps (preview): what the trigger was
        step = "after its first progress line" if trigger else "before any step"
    p.send_signal(sig)
    signalled = time.perf_counter()
    text += p.stdout.read()
    code = p.wait()
    latency = time.perf_counter() - signalled
    return latency, code, step, b"after the signal; stopped" in text, reached


CASES = [
    # (name, scene key or None, argv after the binary ({scene}, {shape}, {out}), trigger, delays)
    ("cage 8192², --vertices 16", None,
     ["cage", "{shape}", "--vertices", "16", "-v", "-o", "{out}/cage.txt"],
     [r"s: reading image alpha\n", r"s: tracing\n"], [0.05, 0.3]),
    ("traced scene 8192²", "trace8k", ["render", "{scene}", "-v", "--cache", "{out}/cache"],
     [r"s: tracing\n"], [0.05, 0.5]),
    ("Green 4K, 1024 vertices", "green4k", ["render", "{scene}", "-v"],
     [r"s: reading image\n", r"s: mesh: size field\n", r"s: mesh: seeds\n",
      r"s: mesh: triangulation\n", r"s: mesh: refinement round 1\n", r"s: coordinates\n"],
     [0.05, 0.3, 0.8]),
    ("harmonic 4K, 64 vertices", "harmonic4k", ["render", "{scene}", "-v"],
     [r"s: harmonic factorization\n"], [0.05, 1.0, 3.0]),
    ("coordinate cache, 400 MB entry", "cached",
     ["render", "{scene}", "-v", "--cache", "{out}/cache"],
     [r"s: coordinate cache store\n", r"s: coordinate cache load\n"], [0.05, 0.5, 1.5]),
    ("8K frames, 16-bit PNG", "frames8k_png", ["render", "{scene}", "-v", "--frames", "1-4"],
     [r"s: reading image\n", r"s: frames\n"], [0.3, 2.0, 4.0]),
    ("8K frames, half EXR", "frames8k_exr", ["render", "{scene}", "-v", "--frames", "1-4"],
     [r"s: frames\n"], [0.3, 2.0, 4.0]),
    ("20,000-vertex ellipse", "ellipse20000", ["render", "{scene}", "-v"],
     [r"s: mesh: size field\n", r"s: mesh: seeds\n", r"s: mesh: refinement round 1\n",
      r"s: coordinates\n"], [0.05, 0.5]),
    ("2K video preview", "preview2k",
     ["preview", "{scene}", "-o", "{out}/p.mp4", "--progress", "lines"], [r"ALF_PROGRESS"],
     [0.05, 0.5]),
    ("200,000-vertex ellipse", "ellipse200000", ["render", "{scene}", "-v"], [None], [3.0]),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--runs", type=int, default=1)
    parser.add_argument("--only", default="", help="cases whose name contains this")
    parser.add_argument("--keep", help="write the scenes here and keep them")
    args = parser.parse_args()
    morphox = os.path.abspath(os.path.join(args.build, "tools", "morphox"))
    folder = args.keep or tempfile.mkdtemp(prefix="morphox-signal-latency-")
    os.makedirs(folder, exist_ok=True)
    if not os.path.exists(os.path.join(folder, "green4k.yaml")):
        print("writing the scenes to", folder, file=sys.stderr)
    paths = write_scenes(folder) if not os.path.exists(os.path.join(folder, "shape8k.png")) else {
        k: os.path.join(folder, k + (".png" if k == "shape8k" else ".yaml"))
        for k in ["green4k", "harmonic4k", "cached", "frames8k_png", "frames8k_exr", "trace8k",
                  "ellipse20000", "ellipse200000", "preview2k", "shape8k"]}
    env = dict(os.environ)
    print("| case | steps signalled in | delays after the step's start | worst | median | exit |"
          " stopped by | temp files left |")
    print("|---|---|---|---|---|---|---|---|")
    try:
        for name, key, argv, triggers, delays in CASES:
            if args.only not in name:
                continue
            for trigger in triggers:
                latencies, codes, stoppers, steps, leftovers = [], set(), set(), set(), 0
                for run in range(args.runs):
                    for delay in delays:
                        out = tempfile.mkdtemp(dir=folder, prefix="run-")
                        env["XDG_CACHE_HOME"] = os.path.join(out, "xdg")  # no traced-cage hits
                        if trigger and "cache load" in trigger:  # an entry to load first
                            subprocess.run([morphox, "render", paths[key], "-q", "--frames", "1",
                                            "--cache", os.path.join(out, "cache"), "-o",
                                            os.path.join(out, "warm.####.png")], env=env,
                                           check=True)
                        full = [morphox] + [a.format(scene=paths.get(key, ""),
                                                     shape=paths["shape8k"], out=out)
                                            for a in argv]
                        if argv[0] == "render":  # frames of its own, never refused as existing
                            ext = ".exr" if "exr" in (key or "") else ".png"
                            full += ["-o", os.path.join(out, "f.####" + ext)]
                        sig = signal.SIGINT if run % 2 else signal.SIGTERM
                        latency, code, step, watchdog, reached = run_once(
                            full, trigger, delay, sig, out, env)
                        if not reached:
                            print("  %s: ended before %r" % (name, trigger), file=sys.stderr)
                            continue
                        latencies.append(latency)
                        codes.add(code)
                        stoppers.add("watchdog" if watchdog else "poll")
                        steps.add(step)
                        for dirpath, _, files in os.walk(out):
                            leftovers += sum(".tmp-" in f for f in files)
                        shutil.rmtree(out, ignore_errors=True)
                if not latencies:
                    continue
                print("| %s | %s | %s | %.3f s | %.3f s | %s | %s | %d |" % (
                    name, ", ".join(sorted(steps)), ", ".join("%g s" % d for d in delays),
                    max(latencies), statistics.median(latencies),
                    "/".join(str(c) for c in sorted(codes)), "/".join(sorted(stoppers)),
                    leftovers), flush=True)
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
