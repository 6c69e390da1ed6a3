"""Shared fixtures of the morphox module's tests (run by the CTest entry `python_tests`:
/usr/bin/python3 -m pytest tests/python with PYTHONPATH=build/python)."""

import os
import pathlib
import shutil
import subprocess
import tempfile

import numpy as np
import pytest

import morphox

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def pytest_configure(config):
    # Traced cages are cached under $XDG_CACHE_HOME/morphox: a folder of the run's own (for the
    # module and the CLI it runs), not the user's cache.
    config.morphox_cache = tempfile.mkdtemp(prefix="morphox-python-tests-")
    os.environ["XDG_CACHE_HOME"] = config.morphox_cache


def pytest_unconfigure(config):
    shutil.rmtree(config.morphox_cache, ignore_errors=True)


def cli_binary() -> str:
    """The morphox program of the same build (CTest sets MORPHOX_BINARY)."""
    return os.environ.get("MORPHOX_BINARY", str(ROOT / "build" / "tools" / "morphox"))


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    return subprocess.run([cli_binary(), *args], capture_output=True, text=True, check=check)


def bits(array: np.ndarray) -> np.ndarray:
    """The float32 array's bit patterns, so that equality is bit for bit (-0, NaN)."""
    assert array.dtype == np.float32
    return np.ascontiguousarray(array).view(np.uint32)


def small_image(path: pathlib.Path, size: int = 48) -> pathlib.Path:
    """A size × size RGBA PNG: an opaque disc of a gradient on a transparent ground."""
    y, x = np.mgrid[0:size, 0:size]
    inside = (x - size / 2 + 0.5) ** 2 + (y - size / 2 + 0.5) ** 2 < (size * 0.4) ** 2
    rgba = np.zeros((size, size, 4), np.uint8)
    rgba[..., 0] = (255 * x / size).astype(np.uint8)
    rgba[..., 1] = (255 * y / size).astype(np.uint8)
    rgba[..., 2] = 128
    rgba[..., 3] = np.where(inside, 255, 0)
    rgba[..., :3] *= inside[..., None].astype(np.uint8)
    morphox.write_frame(rgba, path, depth="8")
    return path


def small_scene(image: pathlib.Path, **extra) -> dict:
    """A dict scene on small_image: a square cage, a stretch and a turn over 8 frames."""
    size = 48
    scene = {
        "morphox": 1,
        "image": str(image),
        "cage": [[2, 2], [size - 2, 2], [size - 2, size - 2], [2, size - 2]],
        "timeline": {
            "fps": 24,
            "keys": [
                {"frame": 1, "pose": "rest"},
                {"frame": 8, "pose": {"scale": {"by": [1.2, 0.8]}, "rotate": {"degrees": 20}}},
            ],
        },
    }
    scene.update(extra)
    return scene


@pytest.fixture
def disc(tmp_path) -> pathlib.Path:
    return small_image(tmp_path / "disc.png")
