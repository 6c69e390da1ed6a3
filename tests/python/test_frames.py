"""shot.render(n) is the command line's frame: bit for bit the float EXR `morphox render`
writes, for every example (a shot of layers and one of its layers alone too)."""

import pytest

import morphox
from conftest import EXAMPLES, bits, run_cli

# (scene, frame): a frame in the middle of each example's animation.
CASES = [
    ("01_star_to_circle/scene.yaml", 24),
    ("02_l_to_rectangle/scene.yaml", 12),
    ("03_green_partial/scene.yaml", 12),
    ("04_spin/arap.yaml", 20),
    ("04_spin/linear.yaml", 20),
    ("05_harmonic_l/scene.yaml", 12),
    ("06_eased_star/scene.yaml", 30),  # motion blur
    ("07_traced/scene.yaml", 24),  # traced cage
    ("08_shot/scene.yaml", 30),  # layers, parents, order, opacity
]


def cli_frame(folder, scene, frame, *flags):
    folder.mkdir()
    pattern = folder / "f.####.exr"
    # The scene's own passes (08: layers, cryptomatte) would add channels; rgba is the frame.
    run_cli("render", str(scene), "--frames", str(frame), "-o", str(pattern), "-q",
            "--set", "output.depth=float", "--set", "output.passes=[rgba]", *flags)
    return morphox.read_image(folder / f"f.{frame:04d}.exr")


@pytest.mark.parametrize("name,frame", CASES, ids=[c[0].split("/")[0] for c in CASES])
def test_render_is_the_cli_float_exr(tmp_path, name, frame):
    scene = EXAMPLES / name
    expected = cli_frame(tmp_path / "frame", scene, frame)
    shot = morphox.load(scene).prepare()
    image = shot.render(frame)
    assert image.shape == (shot.canvas["height"], shot.canvas["width"], 4)
    assert image.dtype.name == "float32" and image.flags.c_contiguous
    assert (bits(image) == bits(expected)).all()
    if shot.layers:
        alone = cli_frame(tmp_path / "arm", scene, frame, "--layer", "arm")
        assert (bits(shot.render(frame, layer="arm")) == bits(alone)).all()
        assert (bits(shot.render(frame, layer="arm")) != bits(image)).any()


def test_frames_come_without_a_copy():
    shot = morphox.load(EXAMPLES / "02_l_to_rectangle/scene.yaml").prepare()
    image = shot.render(1)
    assert not image.flags.owndata and image.base is not None  # the library's buffer
    assert image.flags.writeable
    planes = shot.render(1, passes=["st", "coverage", "motion"])
    assert set(planes) == {"st", "coverage", "motion"}
    h, w = image.shape[:2]
    assert planes["st"].shape == (h, w, 2) and planes["motion"].shape == (h, w, 2)
    assert planes["coverage"].shape == (h, w)
    assert not planes["st"].flags.owndata


def test_passes_of_a_shot_are_named_by_layer():
    shot = morphox.load(EXAMPLES / "08_shot/scene.yaml").prepare()
    planes = shot.render(12, passes=["rgba", "coverage"])
    assert set(planes) == {"rgba"} | {f"{layer}.coverage" for layer in shot.layers}
    arm = shot.render(12, passes=["coverage"], layer="arm")
    assert (arm["coverage"] == planes["arm.coverage"]).all()
    with pytest.raises(ValueError, match="no layer named 'leg'"):
        shot.render(12, layer="leg")
