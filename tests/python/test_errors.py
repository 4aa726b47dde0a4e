# Bad input raises synopsis.InputError, a ValueError, with the CLI's one line.
import json

import numpy as np
import pytest

import synopsis
from conftest import WALK, cli_error, run_cli


def message(call, *args, **kwargs):
    with pytest.raises(ValueError) as caught:
        call(*args, **kwargs)
    assert isinstance(caught.value, synopsis.InputError)
    text = str(caught.value)
    assert "\n" not in text
    return text


def test_input_error_is_a_value_error():
    assert issubclass(synopsis.InputError, ValueError)


def test_missing_file(tmp_path):
    missing = str(tmp_path / "missing.bvh")
    assert message(synopsis.load, missing) == cli_error("info", missing)


def test_bad_bvh(tmp_path):
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n")
    text = message(synopsis.load, bad)
    assert text == cli_error("info", bad)
    assert text == f"{bad}:5:1: expected the z of OFFSET (a finite number), found the end of the file"


def test_not_a_clip(tmp_path):
    assert message(synopsis.load, tmp_path / "walk.txt") == cli_error("info", tmp_path / "walk.txt")


def test_unknown_method(walk):
    text = message(synopsis.select, walk, method="best")
    assert text == cli_error("select", WALK, "--method", "best")
    assert text.startswith("unknown method 'best'; expected one of pose|rmds|")


def test_too_many_poses(walk):
    text = message(synopsis.select, walk, poses=100, rate=1)
    assert text == cli_error("select", WALK, "--poses", 100, "--rate", 1)
    assert text.startswith(f"{WALK}: asked for 100 poses but the clip has only 3 analysis frames")


def test_prior_outside_the_clip(walk):
    assert message(synopsis.select, walk, priors=[400]) == cli_error("select", WALK, "--prior", 400)


def test_setting_the_method_does_not_use(walk):
    assert message(synopsis.select, walk, method="uniform", dims=3) == \
        cli_error("select", WALK, "--method", "uniform", "--dims", 3)


def test_select_arguments(walk, tmp_path):
    assert message(synopsis.select, walk, poses=0) == "select: poses must be >= 1, not 0"
    assert message(synopsis.select, walk, poses=3, threshold=0.1) == "select: give poses or threshold, not both"
    assert message(synopsis.select, walk, delta=-1).startswith("select: delta must be > 0")
    assert message(synopsis.select, walk, loess_degree=3) == "loess_degree must be 1 or 2, not 3"
    assert message(synopsis.select, walk, threads=-1).startswith("threads must be >= 0")
    # A weights dict is checked as the file with the same JSON; the module calls it "weights".
    (tmp_path / "weights").write_text(json.dumps({"Nobody": 2}))
    theirs = cli_error("select", WALK, "--weights", tmp_path / "weights")
    assert message(synopsis.select, walk, weights={"Nobody": 2}) == theirs.replace(str(tmp_path / "weights"), "weights")


def test_render_arguments(walk):
    assert message(synopsis.render, walk, style="fancy").startswith(
        "render: unknown style 'fancy'; expected one of auto, strobe")
    assert message(synopsis.render, walk, width=4) == "render: width 4 is less than 8"
    assert message(synopsis.render, walk, spp=10**6) == \
        "render: spp 1000000 is more than 4096 (SYNOPSIS_MAX_SPP raises it)"
    assert message(synopsis.render, walk, style="strobe", layout="grid-2x2") == \
        cli_error("render", WALK, "-o", "x.png", "--style", "strobe", "--layout", "grid-2x2")
    assert message(synopsis.render, walk, output="picture.gif") == \
        "picture.gif: expected an output file ending in .png, .exr, .pdf or .svg"


def chain(**changes):
    arrays = dict(names=["a", "b", "c"], parents=[-1, 0, 1], offsets=np.zeros((3, 3)),
                  rotations=np.tile([1.0, 0, 0, 0], (10, 3, 1)), translations=np.zeros((10, 3)), frame_time=0.01)
    arrays.update(changes)
    return arrays


def test_from_arrays_checks_its_arrays():
    make = synopsis.Clip.from_arrays
    assert make(**chain()).frame_count == 10
    assert message(make, **chain(offsets=np.zeros((2, 3)))) == \
        "from_arrays: offsets: expected (3, 3), one row a joint, found shape (2, 3)"
    assert message(make, **chain(rotations=np.zeros((10, 3, 3)))) == \
        "from_arrays: rotations: expected (frames, 3, 4): a unit quaternion (w, x, y, z) a joint a frame, " \
        "found shape (10, 3, 3)"
    assert message(make, **chain(translations=np.zeros((9, 3)))).startswith(
        "from_arrays: translations: expected (10, 3) root positions or (10, 3, 3) local translations")
    assert message(make, **chain(parents=[-1, 2, 1])) == \
        "from_arrays: parents[1] is 2; expected a joint before it, 0..0 (parents come before their children)"
    assert message(make, **chain(parents=[0, 0, 1])).startswith("from_arrays: parents[0] is 0; expected -1")
    assert message(make, **chain(parents=[-1, 0])) == "from_arrays: expected 3 parents (one a joint name), found 2"
    assert message(make, **chain(names=["a", "b", "a"])) == "from_arrays: joint name 'a' is given twice"
    nan = np.zeros((3, 3))
    nan[1, 2] = np.nan
    assert message(make, **chain(offsets=nan)) == "from_arrays: offsets[1, 2]: expected a finite number, found nan"
    assert message(make, **chain(rotations=np.zeros((10, 3, 4)))).startswith(
        "from_arrays: rotations[0, 0]: expected a unit quaternion")
    assert message(make, **chain(frame_time=0)) == "from_arrays: frame_time must be a positive number of seconds"
    assert message(make, **chain(), up="x") == "up axis 'x': expected auto, y or z"


def test_a_clip_too_short_to_analyse():
    clip = synopsis.Clip.from_arrays(**chain(rotations=np.tile([1.0, 0, 0, 0], (1, 3, 1)),
                                             translations=np.zeros((1, 3))))
    assert "frame" in message(synopsis.select, clip)


def test_load_arguments():
    assert message(synopsis.load, WALK, scale=0) == "load: scale must be in [1e-6, 1e6], not 0.0"
    assert message(synopsis.load, WALK, asf="x.asf") == cli_error("info", WALK, "--asf", "x.asf")


def test_what_the_reader_read_past_is_a_warning(tmp_path):
    longer = tmp_path / "longer.bvh"
    text = open(WALK).read()
    longer.write_text(text + text.rstrip("\n").splitlines()[-1] + "\n")  # one frame line past Frames:
    with pytest.warns(UserWarning) as caught:
        clip = synopsis.load(longer)
    assert clip.frame_count == 344 and len(caught) == 1 and clip.warnings == [str(caught[0].message)]
    cli = run_cli("info", longer)
    assert cli.stderr == f"warning: {clip.warnings[0]}\n"
