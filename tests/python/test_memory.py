"""Memory stays flat over 1,000 renders of a frame: every array's buffer (the library's own,
held by a capsule) is freed with the array; nothing accumulates in Python (tracemalloc) or
outside it (RSS)."""

import gc
import tracemalloc

import morphox
from conftest import small_scene


def rss_bytes() -> int:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4096


def test_memory_is_flat_over_a_thousand_renders(disc):
    scene = morphox.Scene.from_dict(small_scene(disc, canvas={"size": [256, 256]}))
    shot = scene.prepare()
    frame_bytes = 256 * 256 * 4 * 4  # 1 MB: a leak of every frame would be 1 GB

    def render_many(count):
        for i in range(count):
            image = shot.render(1 + i % 8)
            planes = shot.render(1 + i % 8, passes=["st", "coverage"])
            assert image[0, 0, 3] >= 0 and planes["st"].shape == (256, 256, 2)

    render_many(100)  # warm up: the allocator's and the thread pool's own state
    gc.collect()
    tracemalloc.start()
    before_python = tracemalloc.take_snapshot()
    before_rss = rss_bytes()
    render_many(1000)
    gc.collect()
    after_rss = rss_bytes()
    after_python = tracemalloc.take_snapshot()
    tracemalloc.stop()
    python_growth = sum(s.size_diff for s in after_python.compare_to(before_python, "filename"))
    assert python_growth < 64 * 1024, f"Python allocations grew by {python_growth} bytes"
    assert after_rss - before_rss < 8 * frame_bytes, \
        f"RSS grew by {(after_rss - before_rss) / 1e6:.1f} MB over 1,000 renders"
