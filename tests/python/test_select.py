# synopsis.select and synopsis.aspects: the CLI's answers (`select --json`, `aspects --raw`).
import json

import numpy as np
import pytest

import synopsis
from conftest import WALK, cli_json, run_cli


def poses_of(selection):
    return [{"rank": p.rank, "frame": p.frame, "time": p.time, "score": p.score} for p in selection.poses]


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        ({}, []),  # the defaults: 5 poses by the pose method at 30 fps
        ({"poses": 7, "method": "rmds"}, ["--poses", "7", "--method", "rmds"]),
        ({"poses": 6, "method": "uniform"}, ["--poses", "6", "--method", "uniform"]),
        ({"poses": 4, "priors": [200], "rate": 0}, ["--poses", "4", "--prior", "200", "--rate", "0"]),
        ({"threshold": 0.5, "method": "pca", "dims": 3}, ["--threshold", "0.5", "--method", "pca", "--dims", "3"]),
    ],
)
def test_select_equals_the_cli(walk, kwargs, flags):
    ours = synopsis.select(walk, **kwargs)
    theirs = cli_json("select", WALK, "--json", *flags)
    assert poses_of(ours) == theirs["poses"]  # the same frames, ranks and scores, to the last bit
    assert ours.method == theirs["method"]
    assert ours.dims == theirs["dims"]
    assert ours.stress == theirs["stress"]
    assert ours.delta == theirs.get("delta") and ours.gamma == theirs.get("gamma")
    assert ours.reference_frame == theirs["reference_frame"]
    assert len(ours.analysis_frames) == theirs["analysis_frames"]
    assert ours.analysis_frame_time == theirs["analysis_frame_time"]
    if ours.stress is not None:
        assert ours.stress_per_matrix == theirs["stress_per_matrix"]
        assert (ours.iterations, ours.converged, ours.scalable) == (
            theirs["iterations"], theirs["converged"], theirs["scalable"])


def test_curve_and_r(walk):
    s = synopsis.select(walk, poses=5)
    n = len(s.analysis_frames)
    assert n == 86  # frames 1..343 of a 120 fps clip, every 4th (frame 0 is the T-pose)
    assert s.analysis_frames[0] == 1 and np.all(np.diff(s.analysis_frames) == 4)
    assert s.curve.shape[0] == n and s.smooth_curve.shape == s.curve.shape and s.r.shape == (n,)
    # r_p = |C(p) - C-bar(p)| (Eq. 7), 0 at the end frames; the first pick is its largest.
    np.testing.assert_allclose(s.r, np.linalg.norm(s.curve - s.smooth_curve, axis=1), rtol=1e-12, atol=1e-12)
    assert s.r[0] == pytest.approx(0, abs=1e-12) and s.r[-1] == pytest.approx(0, abs=1e-12)
    first = s.poses[0]
    assert first.rank == 1 and first.index == int(np.argmax(s.r)) and first.score == s.r[first.index]
    for p in s.poses:
        assert s.analysis_frames[p.index] == p.frame and p.time == p.frame * walk.frame_time
    assert repr(first).startswith("Pose(rank=1, frame=")


def test_baselines_have_no_r(walk):
    s = synopsis.select(walk, poses=3, method="uniform")
    assert s.r.shape == (0,) and s.delta is None and s.stress is None


def test_threads_do_not_change_the_answer(walk):
    one = synopsis.select(walk, poses=7, method="rmds", threads=1)
    two = synopsis.select(walk, poses=7, method="rmds", threads=2)
    assert poses_of(one) == poses_of(two)
    np.testing.assert_array_equal(one.curve, two.curve)


def test_weights_as_a_dict_or_a_file(walk, tmp_path):
    weights = {"velocities": {"*": 0}}
    (tmp_path / "w.json").write_text(json.dumps(weights))
    theirs = cli_json("select", WALK, "--json", "--weights", tmp_path / "w.json")
    assert poses_of(synopsis.select(walk, weights=weights)) == theirs["poses"]
    assert poses_of(synopsis.select(walk, weights=tmp_path / "w.json")) == theirs["poses"]


def test_aspects_equal_the_clis_matrices(walk, tmp_path):
    ours = synopsis.aspects(walk)
    run_cli("aspects", WALK, "-o", tmp_path, "--raw")
    described = json.loads((tmp_path / "aspects.json").read_text())
    assert ours.frames.tolist() == described["frames"]
    assert ours.frame_time == described["frame_time"]
    assert ours.reference_frame == described["reference_frame"] == 0
    for name in ("positions", "angles", "velocities", "angular_speeds"):
        matrix = ours.affinity[name]
        assert matrix.dtype == np.float32 and matrix.shape == (86, 86)
        np.testing.assert_array_equal(matrix, np.load(tmp_path / f"{name}.npy"))
        assert ours.features[name].shape[0] == 86
        assert [{"joint": b["joint"], "columns": b["columns"], "weight": b["weight"]} for b in ours.blocks[name]] == \
            described["aspects"][name]["blocks"]
    assert ours.features["positions"].shape[1] == 3 * len(ours.blocks["positions"])
