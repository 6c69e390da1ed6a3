"""Errors: SceneError (a ValueError) with .diagnostics tuples and the command line's text; dict
scenes' problems are named by field path; OSError and FileExistsError for outputs."""

import copy

import pytest

import morphox
from conftest import EXAMPLES, run_cli, small_scene


def problems(d, **kwargs):
    with pytest.raises(morphox.SceneError) as caught:
        morphox.Scene.from_dict(d, **kwargs)
    return caught.value


def test_a_dicts_problems_are_named_by_their_path(disc):
    d = small_scene(disc)
    d["timeline"]["keys"][1]["frame"] = "8"  # text, not a whole number
    d["timeline"]["speed"] = 2
    d["coordinates"] = {"method": "bilinear"}
    del d["cage"]
    error = problems(d)
    assert isinstance(error, ValueError)
    by_path = {p.path: p for p in error.diagnostics}
    assert set(by_path) == {"cage", "coordinates.method", "timeline.keys[1].frame",
                            "timeline.speed"}
    frame = by_path["timeline.keys[1].frame"]
    assert frame == ("<dict>", None, None, "timeline.keys[1].frame",
                     "timeline.keys[1].frame: expected a whole number, got '8'")
    assert frame.file == "<dict>" and frame.line is None and frame.column is None
    assert str(error) == "\n".join(f"{p.file}: error: {p.message}" for p in error.diagnostics)


def test_paths_inside_layers_and_poses(disc):
    shot = morphox.load(EXAMPLES / "08_shot/scene.yaml").to_dict()
    shot["layers"][1]["keys"][1]["pose"]["rotate"]["degrees"] = "a lot"
    shot["layers"][3]["opacity"] = 2
    paths = [p.path for p in problems(shot).diagnostics]
    assert paths == ["layers[1].keys[1].pose.rotate.degrees", "layers[3].opacity"]


def test_str_is_the_command_lines_text(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("morphox: 1\nimage: star.png\ncage: [[0, 0], [10, 0]]\n"
                   "timeline:\n  fps: -3\n  keys: [{frame: 1, pose: rest}]\n")
    with pytest.raises(morphox.SceneError) as caught:
        morphox.load(bad)
    cli = run_cli("check", str(bad), check=False)
    assert cli.returncode == 2
    assert str(caught.value) + "\n" == cli.stderr
    first = caught.value.diagnostics[0]
    assert (first.file, first.line, first.column, first.path) == (str(bad), 3, 7, "cage")
    missing = tmp_path / "missing.yaml"
    with pytest.raises(morphox.SceneError) as caught:
        morphox.load(missing)
    assert str(caught.value) + "\n" == run_cli("check", str(missing), check=False).stderr


def test_an_unreadable_image_is_a_scene_error_as_in_the_cli(tmp_path, disc):
    scene = morphox.Scene.from_dict(small_scene(tmp_path / "nothing.png"))
    with pytest.raises(morphox.SceneError) as caught:
        scene.prepare()
    (d,) = caught.value.diagnostics
    assert (d.file, d.line, d.path) == ("<dict>", None, "image")
    assert "cannot read image" in d.message


def test_set_names_the_override_and_keeps_the_scene(disc):
    scene = morphox.Scene.from_dict(small_scene(disc))
    before = scene.to_dict()
    with pytest.raises(morphox.SceneError) as caught:
        scene.set("timeline.fps", -3)
    (d,) = caught.value.diagnostics
    assert (d.file, d.line, d.path) == ("--set timeline.fps=-3", None, "timeline.fps")
    assert scene.to_dict() == before and scene.overrides == []
    with pytest.raises(morphox.SceneError, match="cage.7"):
        scene.set("cage[7]", [1, 2])


def test_values_that_are_not_yaml_are_type_errors(disc):
    d = small_scene(disc)
    d["timeline"]["keys"][0]["pose"] = object()
    with pytest.raises(TypeError, match=r"timeline\.keys\[0\]\.pose: <class 'object'>"):
        morphox.Scene.from_dict(d)
    with pytest.raises(TypeError, match="a key must be text"):
        morphox.Scene.from_dict({"morphox": 1, 3: "x"})


def test_write_failures_are_os_errors_with_the_path(tmp_path, disc):
    shot = morphox.Scene.from_dict(small_scene(disc)).prepare()
    blocked = tmp_path / "file"
    blocked.write_text("not a folder")
    pattern = str(blocked / "f.####.png")
    with pytest.raises(OSError) as caught:
        shot.write(frames="1-2", path=pattern)
    assert caught.value.filename == pattern
    (tmp_path / "d").mkdir()
    (tmp_path / "d/f.0002.png").mkdir()  # not a file: refused when its frame is written
    with pytest.raises(OSError) as frame_two:
        shot.write(frames="1-2", path=str(tmp_path / "d/f.####.png"), overwrite=True)
    assert frame_two.value.filename == str(tmp_path / "d/f.0002.png")
    assert isinstance(frame_two.value, IsADirectoryError)  # its errno, from the reason
    assert "it is a directory" in str(frame_two.value)
    shot.write(frames="1-2", path=str(tmp_path / "f.####.png"))
    with pytest.raises(FileExistsError) as exists:
        shot.write(frames="1-2", path=str(tmp_path / "f.####.png"))
    assert exists.value.filename == str(tmp_path / "f.0001.png")
    report = shot.write(frames="1-3", path=str(tmp_path / "f.####.png"), skip_existing=True)
    assert (report["rendered"], report["skipped"]) == (1, 2)
    with pytest.raises(ValueError, match="no frame number"):
        shot.write(frames="1-2", path=str(tmp_path / "f.png"))
    with pytest.raises(morphox.SceneError) as no_placeholder:
        copy_scene = small_scene(disc, output={"path": str(tmp_path / "one.png")})
        morphox.Scene.from_dict(copy_scene).prepare().write(frames="1-2")
    assert no_placeholder.value.diagnostics[0].path == "output.path"
