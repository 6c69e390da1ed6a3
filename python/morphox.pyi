"""Animate a 2D image with a keyframed polygon cage (docs/python.md).

Scenes come from YAML files, YAML text or dicts; a prepared Shot renders frames into numpy
arrays (linear premultiplied float RGBA, no copy) or writes them as `morphox render` does.
Positions are in source pixels: origin at the image's top-left, x right, y down, pixel centres
at +0.5. The GIL is released while the library works; Ctrl-C stops a long prepare or write.
"""

import os
from typing import Any, Callable, Iterable, NamedTuple, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, os.PathLike]
ArrayLike = npt.ArrayLike

class Diagnostic(NamedTuple):
    """One problem of a scene."""

    file: str
    """The scene's path as given, '<dict>' for Scene.from_dict, '--set KEY=VALUE' for set()."""
    line: int | None
    """1-based line in the file; None without a position (dict scenes, overrides)."""
    column: int | None
    """1-based column; None without a position."""
    path: str | None
    """The field's path, 'timeline.keys[1].frame'; None when it concerns no one field."""
    message: str
    """What is wrong; starts with the field's path."""

class SceneError(ValueError):
    """A scene that cannot be used as it is: thrown by load, loads, from_dict and set (every
    problem at once) and by prepare and write (an unreadable image, over the memory limit, an
    output path that cannot take the frames). str() is the command line's text, one
    `file:line:col: error: message` line per problem."""

    diagnostics: list[Diagnostic]

def load(path: PathLike) -> Scene:
    """Loads, checks and completes the YAML scene at `path`: defaults filled, relative paths
    resolved against the scene's folder, `cage: {trace: ...}` traced. Raises SceneError."""

def loads(text: str, origin: str = "<string>") -> Scene:
    """load() for YAML text; `origin` names it in diagnostics, and relative paths resolve
    against origin's folder (the working directory when it has none)."""

class Scene:
    """A loaded, checked scene (docs/scene-format.md)."""

    @staticmethod
    def from_dict(d: dict[str, Any], base: PathLike | None = None) -> Scene:
        """A scene from the YAML structure as dicts, lists or tuples, str, int, float, bool
        and None (numpy arrays and scalars through tolist()): what a scene file holds, loaded
        and checked as the file would be. A str is always text (`"24"` is not a frame
        number), an int a whole number, a float a number. Relative paths resolve against
        `base` (default: the working directory at this call). Problems are SceneErrors whose
        diagnostics have file '<dict>', line and column None and the field's path
        ('timeline.keys[1].frame'); a value of another type is a TypeError naming its path."""

    def set(self, key: str, value: Any) -> None:
        """Overrides one field as `morphox render --set KEY=VALUE` does: `key` a dotted path
        ('sampling.filter', 'timeline.keys[1].frame', 'cage[0]'; missing maps are created,
        list items must exist), `value` YAML text when a str ('bicubic', '[512, 512]') or any
        scene value (0.5, [512, 512], {'spacing': 8}). The scene is loaded again with every
        override so far; on a problem SceneError is raised (named '--set KEY=VALUE') and the
        scene is left as it was."""

    def to_dict(self) -> dict[str, Any]:
        """The scene's document with the overrides applied and its relative paths (image,
        each layer's image, output.path) made absolute: Scene.from_dict(scene.to_dict())
        loads the same scene from any folder and renders the same frames. Defaults are not
        filled in: it is what was written."""

    def to_yaml(self) -> str:
        """to_dict() as YAML text; loads(scene.to_yaml()) loads the same scene."""

    def prepare(
        self,
        threads: int = 0,
        memory_limit: int | None = None,
        progress: Callable[[str], Any] | None = None,
        cache: PathLike | None = None,
    ) -> Shot:
        """Prepares the scene once for any number of frames: reads and linearises the image,
        builds the rest mesh and the coordinate table (or loads them from the coordinate
        cache folder `cache`, docs/farm.md). `threads`: 0 = all cores (results do not depend
        on it); `memory_limit`: bytes, None = 75 % of physical memory (a scene estimated to
        need more is a SceneError at the responsible field). `progress` is called on this
        thread with each phase as it starts: 'reading_image', 'building_mesh',
        'computing_coordinates', 'done'. The GIL is released; Ctrl-C (KeyboardInterrupt)
        stops it at its next check between phases; an exception raised by `progress` stops
        it too and is raised."""

    @property
    def file(self) -> str:
        """The scene's path, loads' origin, or '<dict>'."""
    @property
    def overrides(self) -> list[str]:
        """The set() calls so far, as 'KEY=VALUE' strings."""
    @property
    def frames(self) -> list[int]:
        """The frames the scene renders by default (timeline.frames), in order."""
    @property
    def layers(self) -> list[str]:
        """A shot's layer names in the scene's order; [] for a single image."""
    @property
    def output_path(self) -> str:
        """output.path, resolved against the scene's folder ('' when not given)."""

class Shot:
    """A prepared scene. Immutable; render, write and verify may run from several threads at
    once (each parallelises internally) and always give the same pixels."""

    @property
    def frames(self) -> list[int]:
        """The scene's default frames (timeline.frames)."""
    @property
    def layers(self) -> list[str]:
        """A shot's layer names; [] for a single image."""
    @property
    def canvas(self) -> dict[str, Any]:
        """The output window: {'width', 'height' (pixels), 'offset' (x, y: where source
        pixel (0, 0) lands, single images), 'origin' (x, y: the canvas point output pixel
        (0, 0) shows; (0, 0) unless canvas: {size: fit})}."""
    @property
    def report(self) -> dict[str, Any]:
        """What preparing did: 'seconds' and the phases' '*_seconds', 'cache_used',
        'cache_lookup', 'mesh_vertices', 'mesh_triangles', 'table_bytes',
        'estimated_bytes', 'memory_limit'."""

    def render(
        self, frame: int, passes: Sequence[str] | None = None, layer: str | None = None
    ) -> Any:
        """Frame `frame` (any number, also outside frames) as the scene's frames are written,
        motion blur included: a float32 array of shape (height, width, 4), linear-light
        premultiplied RGBA, rows top to bottom; its buffer is the library's own (no copy),
        freed with the array. With `layer`, one layer of a shot alone (after its opacity, on
        a transparent canvas, placed by its parents; as `render --layer`).

        With `passes` (any of 'rgba', 'st', 'coverage', 'motion'), a dict of float32 arrays
        instead: 'rgba' (H, W, 4; a second render), 'st' (H, W, 2: s, t of the source point
        shown, Nuke's STMap convention), 'coverage' (H, W) and 'motion' (H, W, 2: forward
        motion u, v in pixels to the next frame), as docs/passes.md describes them. A shot
        of layers gives each layer's planes, named '<layer>.st' and so on (with `layer`, that
        layer's, unprefixed). Passes need the forward mapping (ValueError otherwise). The GIL
        is released while rendering; Ctrl-C (KeyboardInterrupt) stops it within a band of
        rows."""

    def write(
        self,
        frames: str | int | Iterable[int] | None = None,
        path: str | None = None,
        overwrite: bool = False,
        skip_existing: bool = False,
        layer: str | None = None,
        progress: Callable[[dict[str, Any]], Any] | None = None,
    ) -> dict[str, Any]:
        """Renders and writes frames in parallel as `morphox render` does, in the scene's
        output settings (depth, compression, passes), each to a temp name renamed into
        place. `frames`: a spec ('1-48', '1-48x2', '1,5,9'), a frame, a list, or None (the
        scene's frames); `path`: a pattern ('out/f.####.exr', '%04d'), None = output.path.
        Existing outputs: refused (FileExistsError, before anything is rendered) unless
        `overwrite` or `skip_existing`. `progress` is called on this thread with one dict per
        finished frame: frame, done, total, seconds, render_seconds, encode_seconds, skipped.
        Returns {'rendered', 'skipped', 'seconds', 'render_seconds', 'encode_seconds'}.
        Failures writing a frame are OSErrors whose filename is the path; a bad output.path
        is a SceneError, a bad `path` a ValueError (or OSError for its folder). The GIL is
        released; Ctrl-C stops it between frames (frames already written stay complete) and
        raises KeyboardInterrupt."""

def verify(shot: Shot, frame: int, tolerance: float = 0.1) -> dict[str, Any]:
    """Renders the frame's st pass and measures |F(x) - y| against the exact deformation at
    every drawn pixel, as `morphox verify --json`: {'frame', 'pixels', 'max_px',
    'median_px', 'tolerance_px', 'pass'} (errors in canvas pixels; pass = max < tolerance).
    Single-image scenes with the forward mapping only (ValueError otherwise)."""

def trace_cage(
    image: PathLike | ArrayLike,
    margin: float = 4.0,
    vertices: int | None = None,
    tolerance: float = 1.0,
    alpha: float | None = None,
    largest: bool = False,
) -> npt.NDArray[np.float64]:
    """A cage around the visible pixels of an image (docs/tracing.md), as `morphox cage`:
    float64 (N, 2), clockwise on screen. `image`: a path, or a C-contiguous float32 / float64
    / uint8 array (H, W, 4) RGBA (uint8 / 255; only alpha is read) or (H, W) alpha.
    `margin`, `tolerance` in px; `vertices`: exactly that many; `alpha`: the threshold
    (default: visible after 8-bit rounding); `largest`: only the largest shape. ValueError
    when nothing is visible or the options are impossible."""

def coordinates(
    method: str,
    cage: ArrayLike,
    points: ArrayLike,
    open_edges: Sequence[int] = (),
    spacing: float = 16.0,
    tolerance: float = 1.2e-3,
) -> npt.NDArray[np.float64]:
    """The coordinates of `points` (P, 2) against the simple polygon `cage` (N, 2), as
    `morphox coords`: float64 (P, N) for 'mean-value' (exact, anywhere) and 'harmonic' (the
    FEM solution on the renderer's mesh of `spacing` px and `tolerance`; zeros outside the
    cage), (P, 2N) for 'green' (phi then psi; beyond the `open_edges` continued, elsewhere
    outside the raw Green coordinates). ValueError for a cage that is not simple."""

def read_image(
    path: PathLike, colour_space: str = "", layer: str = ""
) -> npt.NDArray[np.float32]:
    """An image file as morphox reads sources: float32 (H, W, 4), linear premultiplied RGBA
    (from the file's colour space, or `colour_space`); `layer`: one layer of a PSD or
    OpenRaster file. A float EXR frame reads back bit for bit. OSError on failure."""

def write_frame(
    image: ArrayLike, path: PathLike, depth: str = "8", fps: int = 24
) -> None:
    """Writes a float32 / float64 / uint8 (H, W, 4) array (linear premultiplied) as morphox
    writes frames: .png / .tif / .jpg sRGB with straight alpha at depth '8' or '16', .exr
    linear premultiplied 'half' or 'float'. OSError on failure."""

def keep_large_allocations_for_reuse() -> None:
    """Keeps freed frame buffers (33 MB for 1080p) in the heap instead of unmapping them, as
    the morphox command does, so repeated renders do not pay fresh page faults. Process-wide
    and for good; results are the same without it."""
