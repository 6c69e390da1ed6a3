"""The rest of the module: tracing from paths and arrays of every accepted type, coordinates,
verification, writing, the stub file."""

import ast
import pathlib

import numpy as np
import pytest

import morphox
from conftest import EXAMPLES, bits, run_cli, small_scene

STUB = pathlib.Path(morphox.__file__).with_name("morphox.pyi")


def test_trace_cage_reads_paths_and_arrays_alike():
    path = EXAMPLES / "07_traced/creature.png"
    cage = morphox.trace_cage(path, margin=4, vertices=16)
    assert cage.shape == (16, 2) and cage.dtype == np.float64
    cli = run_cli("cage", str(path), "--margin", "4", "--vertices", "16", "-o", "-").stdout
    rows = [line.split() for line in cli.splitlines() if not line.startswith("#")]
    assert (cage == np.array(rows, float)).all()
    rgba = morphox.read_image(path)
    alpha_u8 = np.round(rgba[..., 3] * 255).astype(np.uint8)
    for image in [rgba, rgba.astype(np.float64), rgba[..., 3].copy(), alpha_u8,
                  np.asfortranarray(rgba)]:  # copied first: not C-contiguous
        assert (morphox.trace_cage(image, margin=4, vertices=16) == cage).all()
    with pytest.raises(ValueError, match="no shape to trace"):
        morphox.trace_cage(np.zeros((8, 8, 4), np.float32))
    with pytest.raises(TypeError, match="float32, float64 or uint8"):
        morphox.trace_cage(np.zeros((8, 8, 4), np.int32))


def test_coordinates_reproduce_the_points():
    cage = np.array([[0, 0], [100, 0], [100, 60], [40, 30], [0, 60]], float)
    points = np.array([[10, 10], [50, 5], [90, 50], [40, 30]], float)
    for method in ["mean-value", "harmonic"]:
        c = morphox.coordinates(method, cage, points, spacing=8)
        assert c.shape == (4, 5)
        assert np.allclose(c.sum(axis=1), 1) and np.allclose(c @ cage, points, atol=1e-6)
    green = morphox.coordinates("green", cage, points.tolist())
    assert green.shape == (4, 10)
    with pytest.raises(ValueError, match="method"):
        morphox.coordinates("bilinear", cage, points)
    with pytest.raises(ValueError):
        morphox.coordinates("mean-value", cage[:2], points)


def test_verify_is_the_clis_json():
    shot = morphox.load(EXAMPLES / "02_l_to_rectangle/scene.yaml").prepare()
    result = morphox.verify(shot, 12)
    cli = run_cli("verify", str(EXAMPLES / "02_l_to_rectangle/scene.yaml"), "--frame", "12",
                  "--json").stdout
    import json
    expected = json.loads(cli)
    assert set(result) == set(expected)
    assert result["pixels"] == expected["pixels"] and result["pass"] is expected["pass"]
    assert float(f"{result['max_px']:.6g}") == expected["max_px"]


def test_write_frame_is_the_clis_file(tmp_path, disc):
    shot = morphox.Scene.from_dict(small_scene(disc)).prepare()
    shot.write(frames=4, path=str(tmp_path / "cli.####.exr"))  # the scene's writer
    morphox.write_frame(shot.render(4), tmp_path / "mine.exr", depth="half")
    assert (tmp_path / "mine.exr").read_bytes() == (tmp_path / "cli.0004.exr").read_bytes()
    back = morphox.read_image(tmp_path / "mine.exr")
    assert np.allclose(back, shot.render(4), atol=1e-3)
    with pytest.raises(ValueError, match="depth"):
        morphox.write_frame(back, tmp_path / "x.exr", depth="12")


def test_the_stub_names_everything_the_module_has():
    tree = ast.parse(STUB.read_text())
    stubbed = {node.name for node in tree.body
               if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
    public = {name for name in dir(morphox) if not name.startswith("_")}
    assert public - stubbed == set() and stubbed - public == set()
    for cls in ["Scene", "Shot"]:
        node = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls)
        members = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        actual = {n for n in dir(getattr(morphox, cls)) if not n.startswith("_")}
        assert members == actual, cls
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef) and not node.name.startswith("_"):
            assert ast.get_docstring(node), f"{node.name} has no docstring"
