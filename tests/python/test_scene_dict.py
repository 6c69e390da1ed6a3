"""Scenes from dicts: a dict-built scene equals its YAML twin; to_dict / to_yaml round-trip;
set() is --set; relative paths resolve against base=."""

import os

import numpy as np
import pytest

import morphox
from conftest import EXAMPLES, bits, small_scene

STAR = EXAMPLES / "01_star_to_circle/scene.yaml"
SHOT = EXAMPLES / "08_shot/scene.yaml"

# Example 01 written as a dict by hand: the YAML file's structure, with its own numbers.
STAR_CAGE = [
    [256, 55], [268.49, 88.06], [280.98, 121.12], [293.47, 154.18],
    [305.96, 187.23], [341.26, 188.9], [376.56, 190.56], [411.86, 192.22],
    [447.16, 193.89], [419.58, 215.98], [392, 238.08], [364.42, 260.17],
    [336.84, 282.27], [346.17, 316.35], [355.49, 350.44], [364.82, 384.53],
    [374.14, 418.61], [344.61, 399.21], [315.07, 379.81], [285.54, 360.4],
    [256, 341], [226.46, 360.4], [196.93, 379.81], [167.39, 399.21],
    [137.86, 418.61], [147.18, 384.53], [156.51, 350.44], [165.83, 316.35],
    [175.16, 282.27], [147.58, 260.17], [120, 238.08], [92.42, 215.98],
    [64.84, 193.89], [100.14, 192.22], [135.44, 190.56], [170.74, 188.9],
    [206.04, 187.23], [218.53, 154.18], [231.02, 121.12], [243.51, 88.06],
]
STAR_DICT = {
    "morphox": 1,
    "image": "star.png",
    "cage": STAR_CAGE,
    "coordinates": {"method": "mean-value", "exterior": "clear"},
    "timeline": {
        "fps": 24,
        "frames": "1-48",
        "interpolation": "linear",
        "keys": [
            {"frame": 1, "pose": "rest"},
            {"frame": 48, "pose": {"from": "rest",
                                   "circle": {"center": [256, 256], "radius": 170}}},
        ],
    },
    "output": {"path": "out/star.####.png", "depth": 8},
}


def same_frames(a, b, frames):
    for frame in frames:
        assert (bits(a.render(frame)) == bits(b.render(frame))).all(), frame


def test_a_dict_scene_equals_its_yaml_twin():
    from_file = morphox.load(STAR)
    from_dict = morphox.Scene.from_dict(STAR_DICT, base=STAR.parent)
    assert from_dict.file == "<dict>"
    assert from_dict.frames == from_file.frames == list(range(1, 49))
    assert from_dict.output_path == str(STAR.parent / "out/star.####.png")
    same_frames(from_file.prepare(), from_dict.prepare(), [1, 30, 48])


def test_numpy_values_are_their_python_values():
    d = dict(STAR_DICT, cage=np.array(STAR_CAGE, np.float64))
    d["timeline"] = dict(STAR_DICT["timeline"], fps=np.int64(24))
    assert morphox.Scene.from_dict(d, base=STAR.parent).to_dict() == \
        morphox.Scene.from_dict(STAR_DICT, base=STAR.parent).to_dict()


@pytest.mark.parametrize("path", [STAR, SHOT], ids=["single image", "layers"])
def test_to_dict_and_to_yaml_round_trip(path, tmp_path, monkeypatch):
    scene = morphox.load(path)
    scene.set("sampling.filter" if path == STAR else "canvas.background", "[0, 0, 0, 0]"
              if path == SHOT else "bicubic")
    d = scene.to_dict()
    monkeypatch.chdir(tmp_path)  # absolute paths: the dict loads from anywhere
    again = morphox.Scene.from_dict(d)
    assert again.to_dict() == d
    from_text = morphox.loads(scene.to_yaml(), "again.yaml")
    assert from_text.to_dict() == d
    shot = scene.prepare()
    same_frames(shot, again.prepare(), [shot.frames[len(shot.frames) // 2]])
    same_frames(shot, from_text.prepare(), [shot.frames[-1]])


def test_set_is_the_command_lines_set():
    scene = morphox.load(STAR)
    scene.set("sampling.filter", "bicubic")  # YAML text, as after --set KEY=
    scene.set("timeline.keys[1].frame", 40)  # or any scene value
    scene.set("canvas.size", [300, 200])
    assert scene.overrides == ["sampling.filter=bicubic", "timeline.keys[1].frame=40",
                               "canvas.size=[300, 200]"]
    d = scene.to_dict()
    assert d["sampling"] == {"filter": "bicubic"}
    assert d["timeline"]["keys"][1]["frame"] == 40
    assert scene.frames == list(range(1, 49))  # timeline.frames is given
    twin = morphox.load(STAR)
    for o in ["sampling.filter=bicubic", "timeline.keys[1].frame=40", "canvas.size=[300, 200]"]:
        key, value = o.split("=", 1)
        twin.set(key, value)
    shot = scene.prepare()
    assert shot.canvas["width"] == 300 and shot.canvas["height"] == 200
    same_frames(shot, twin.prepare(), [20])


def test_relative_paths_resolve_against_base(tmp_path, disc, monkeypatch):
    d = small_scene("disc.png")
    with pytest.raises(morphox.SceneError) as missing:
        morphox.Scene.from_dict(d, base=tmp_path / "elsewhere").prepare()
    assert missing.value.diagnostics[0].path == "image"
    scene = morphox.Scene.from_dict(d, base=tmp_path)
    monkeypatch.chdir(tmp_path)
    default = morphox.Scene.from_dict(d)  # the working directory at from_dict
    monkeypatch.chdir(os.sep)
    same_frames(scene.prepare(), default.prepare(), [4])
    assert default.to_dict()["image"] == str(tmp_path / "disc.png")
