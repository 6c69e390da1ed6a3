#!/usr/bin/env python3
"""Whole-process figures for docs/performance.md (its start-up rows): wall time and peak RSS of
morphox commands that touch no image against a bare C++ program (and one linked only against
OpenImageIO, the old start-up), render's fixed cost, and `morphox coords --method harmonic`
against CGAL's Harmonic_coordinates_2 (tools/bench/cgal_harmonic_points) on the same 2,000
points, with each one's accuracy against a fine reference. Runs are interleaved; medians.

    tools/bench/process_figures.py [--build build] [--runs 7] [--skip-harmonic]
                                   [--reference-build OTHER_BUILD]

--reference-build adds the render rows for another build's morphox (e.g. one that still reads
and writes PNG through the OIIO module), interleaved with ours, for a ratio in the same run.
"""
import argparse, math, os, random, statistics, struct, subprocess, sys, tempfile, time, zlib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def timed(argv):
    """(wall seconds, peak RSS in MB) of one whole process; its output is discarded. The RSS
    comes from /usr/bin/time (a child's high-water mark would otherwise include this Python
    process, copied at fork); the wall time includes /usr/bin/time's own start, as the bare
    program's does."""
    rss_file = os.path.join(tempfile.gettempdir(), "morphox-process-figures-rss-%d" % os.getpid())
    start = time.perf_counter()
    status = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", rss_file] + argv,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    wall = time.perf_counter() - start
    if status != 0:
        sys.exit("failed: " + " ".join(argv))
    return wall, float(open(rss_file).read().split()[-1]) / 1024.0


def medians(commands, runs):
    """Interleaved runs of every command; {name: (median wall s, median RSS MB)}."""
    samples = {name: [] for name in commands}
    for _ in range(runs):
        for name, argv in commands.items():
            samples[name].append(timed(argv))
    return {name: (statistics.median(w for w, _ in s), statistics.median(r for _, r in s))
            for name, s in samples.items()}


def write_png(path, width, height):
    """An opaque grey 8-bit RGB PNG, written without OIIO."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    rows = b"".join(b"\0" + b"\x80" * (3 * width) for _ in range(height))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def star_cage(n=64):
    cage = []
    for k in range(n):
        a, r = 2 * math.pi * k / n, (380.0 if k % 2 else 520.0)
        cage.append((960 + 1.6 * r * math.cos(a), 540 + 0.95 * r * math.sin(a)))
    return cage


def inside(cage, p):
    x, y, c = p[0], p[1], False
    for (x1, y1), (x2, y2) in zip(cage, cage[1:] + cage[:1]):
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


def write_points(path, points):
    with open(path, "w") as f:
        f.writelines("%.17g %.17g\n" % p for p in points)


def position_errors(cage, values, reference):
    """|Σ_i (h_i − h_i^ref) v'_i| per point for a fixed non-affine 100 px pose (as in
    bench_harmonic.cpp): median, p99, max in px."""
    pose = [(x + 70.71 * math.sin(1.7 * k + 0.3), y + 70.71 * math.cos(2.3 * k + 1.1))
            for k, (x, y) in enumerate(cage)]
    errors = []
    for h, r in zip(values, reference):
        dx = sum((a - b) * v[0] for a, b, v in zip(h, r, pose))
        dy = sum((a - b) * v[1] for a, b, v in zip(h, r, pose))
        errors.append(math.hypot(dx, dy))
    errors.sort()
    return errors[len(errors) // 2], errors[int(0.99 * len(errors))], errors[-1]


def coordinates(argv):
    out = subprocess.run(argv, check=True, capture_output=True, text=True).stdout
    return [list(map(float, line.split())) for line in out.splitlines()]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--skip-harmonic", action="store_true")
    ap.add_argument("--reference-build")
    args = ap.parse_args()
    morphox = os.path.join(args.build, "tools", "morphox")
    cgal = os.path.join(args.build, "tools", "bench", "cgal_harmonic_points")
    tmp = tempfile.mkdtemp(prefix="morphox-process-figures-")

    # The references: `int main(){}` with the Release flags, and the same linked to OIIO.
    bare = os.path.join(tmp, "bare.cpp")
    open(bare, "w").write("int main() {}\n")
    flags = ["c++", "-std=c++20", "-O3", "-DNDEBUG", bare]
    subprocess.run(flags + ["-o", os.path.join(tmp, "bare")], check=True)
    subprocess.run(flags + ["-o", os.path.join(tmp, "bare_oiio"), "-Wl,--no-as-needed",
                            "-lOpenImageIO", "-lOpenImageIO_Util"], check=True)
    # What the executable links for its direct PNG/EXR path (renderer/image/direct_io.h).
    subprocess.run(flags + ["-o", os.path.join(tmp, "bare_png_exr"), "-Wl,--no-as-needed",
                            "-lpng16", "-lOpenEXR-3_1", "-lIex-3_1", "-lIlmThread-3_1",
                            "-lImath-3_1"], check=True)

    star = os.path.join(ROOT, "examples", "01_star_to_circle", "scene.yaml")
    square = os.path.join(tmp, "square.txt")
    write_points(square, [(0, 0), (1, 0), (1, 1), (0, 1)])
    one = os.path.join(tmp, "one.txt")
    write_points(one, [(0.5, 0.25)])
    # render's fixed cost: one frame of a 16 × 16 image, nearly all of it start-up and setup.
    tiny = os.path.join(tmp, "tiny")
    os.makedirs(tiny)
    write_png(os.path.join(tiny, "plate.png"), 16, 16)
    tiny_scene = os.path.join(tiny, "scene.yaml")
    with open(tiny_scene, "w") as f:
        f.write("morphox: 1\nimage: plate.png\ncage: [[2, 2], [14, 2], [8, 14]]\n"
                "timeline: {keys: [{frame: 1, pose: rest}]}\n")
    commands = {
        "bare C++ program": [os.path.join(tmp, "bare")],
        "bare C++ program linked to OpenImageIO": [os.path.join(tmp, "bare_oiio")],
        "bare C++ program linked to libpng and OpenEXR": [os.path.join(tmp, "bare_png_exr")],
        "morphox --help": [morphox, "--help"],
        "morphox poses (example 01, 48 frames)": [morphox, "poses", star],
        "morphox coords --method mean-value --cage (square, 1 point)":
            [morphox, "coords", "--method", "mean-value", "--cage", square, "--points", one],
        "morphox check (example 01, PNG)": [morphox, "check", star],
        "morphox check (16 x 16 PNG scene)": [morphox, "check", tiny_scene],
        "morphox render, 1 frame of a 16 x 16 PNG":
            [morphox, "render", tiny_scene, "--progress", "none", "-q", "--overwrite",
             "-o", os.path.join(tmp, "f.#.png")],
        "morphox render, 1 frame of the 512 x 512 example 01":
            [morphox, "render", star, "--frames", "1", "--progress", "none", "-q", "--overwrite",
             "-o", os.path.join(tmp, "f.#.png")],
        "morphox render, 1 frame of a 16 x 16 PNG to EXR":
            [morphox, "render", tiny_scene, "--progress", "none", "-q", "--overwrite",
             "-o", os.path.join(tmp, "f.#.exr")],
    }
    if args.reference_build:
        other = os.path.join(args.reference_build, "tools", "morphox")
        for name in [n for n in commands if n.startswith("morphox render")]:
            argv = list(commands[name])
            argv[0] = other
            argv[-1] = argv[-1].replace("f.#", "ref.#")
            commands["reference " + name] = argv
    print("load average before: %.2f %.2f %.2f" % os.getloadavg())
    for name, (wall, rss) in medians(commands, args.runs).items():
        print("%-62s %8.1f ms %7.1f MB" % (name, wall * 1e3, rss))

    if args.skip_harmonic:
        return
    cage = star_cage()
    rng = random.Random(5)
    xs, ys = [v[0] for v in cage], [v[1] for v in cage]
    points = []
    while len(points) < 2000:
        p = (rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys)))
        if inside(cage, p):
            points.append(p)
    cage_file, points_file = os.path.join(tmp, "star64.txt"), os.path.join(tmp, "points.txt")
    write_points(cage_file, cage)
    write_points(points_file, points)
    ours = [morphox, "coords", "--method", "harmonic", "--cage", cage_file, "--points",
            points_file]
    # Fine references: ours at 2 px with 1/16 of the default tolerance, and CGAL at 2 px.
    reference = coordinates(ours + ["--spacing", "2", "--tolerance", "7.5e-5"])
    cgal_reference = coordinates([cgal, cage_file, points_file, "2"])
    runs = {
        "morphox coords --method harmonic (defaults: 16 px)": ours,
        "morphox coords --method harmonic --spacing 64 --tolerance 0.01":
            ours + ["--spacing", "64", "--tolerance", "0.01"],
        "CGAL Harmonic_coordinates_2, max edge 8 px": [cgal, cage_file, points_file, "8"],
        "CGAL Harmonic_coordinates_2, max edge 4 px": [cgal, cage_file, points_file, "4"],
    }
    print("load average before: %.2f %.2f %.2f" % os.getloadavg())
    times = medians(runs, max(5, args.runs // 2))
    for name, argv in runs.items():
        values = coordinates(argv)
        e = position_errors(cage, values, reference)
        c = position_errors(cage, values, cgal_reference)
        print("%-64s %7.0f ms %6.1f MB  error vs ours@2: median %.3g p99 %.3g max %.3g px; "
              "vs CGAL@2: median %.3g max %.3g px" % (name, times[name][0] * 1e3, times[name][1],
                                                     *e, c[0], c[2]))
    print("reference agreement (ours@2 vs CGAL@2): median %.3g p99 %.3g max %.3g px"
          % position_errors(cage, cgal_reference, reference))


if __name__ == "__main__":
    main()
