# synopsis.load, Clip and Clip.from_arrays: the clip the CLI reads, as arrays, and back.
import numpy as np
import pytest

import synopsis
from conftest import MOCAP, WALK, cli_json


def quaternion_rotate(q, v):
    """Rotates vectors v (..., 3) by unit quaternions q (..., 4) in (w, x, y, z) order."""
    w, xyz = q[..., :1], q[..., 1:]
    t = 2.0 * np.cross(xyz, v)
    return v + w * t + np.cross(xyz, t)


def quaternion_multiply(a, b):
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def test_load_gives_what_info_reports(walk):
    info = cli_json("info", WALK, "--json")
    assert walk.path == WALK
    assert walk.joint_names == info["joints"]
    assert walk.parents == info["parents"]
    assert walk.frame_count == info["frames"] == 344
    assert walk.frame_time == info["frame_time"]
    assert walk.duration == info["duration"]
    assert walk.joint_count == len(info["joints"]) == 31
    assert len(walk.end_sites) == info["end_sites"]
    assert walk.up == info["up"]["file_axis"] == "+y"
    assert walk.rest_frame == info["rest_frame"]
    assert walk.metres_per_unit == info["units"]["metres_per_unit"]
    # info's box covers the world joint positions of the frames of motion (the T-pose left out).
    motion = walk.positions()[info["reference_frame"] + 1 :]
    np.testing.assert_allclose(motion.min(axis=(0, 1)), info["bbox"][0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(motion.max(axis=(0, 1)), info["bbox"][1], rtol=0, atol=1e-9)


def test_root_position_is_the_files_channels(walk):
    lines = open(WALK).read().splitlines()
    first = lines[lines.index("MOTION") + 3].split()  # MOTION, Frames:, Frame Time:, frame 0
    root = np.array([float(v) for v in first[:3]])  # Xposition Yposition Zposition
    assert walk.positions()[0, 0] == pytest.approx(root, abs=1e-12)
    assert walk.translations()[0, 0] == pytest.approx(root, abs=1e-12)


def test_positions_are_the_forward_kinematics_of_rotations_and_translations(walk):
    positions, q, t = walk.positions(), walk.rotations(), walk.translations()
    assert positions.shape == (344, 31, 3) and q.shape == (344, 31, 4) and t.shape == (344, 31, 3)
    assert np.abs(np.linalg.norm(q, axis=-1) - 1).max() < 1e-12
    # world(j) = world(parent) * translate(t_j) * rotate(q_j), in (w, x, y, z)
    world_q, world_p = np.zeros_like(q), np.zeros_like(t)
    for j, p in enumerate(walk.parents):
        if p < 0:
            world_q[:, j], world_p[:, j] = q[:, j], t[:, j]
        else:
            world_p[:, j] = world_p[:, p] + quaternion_rotate(world_q[:, p], t[:, j])
            world_q[:, j] = quaternion_multiply(world_q[:, p], q[:, j])
    np.testing.assert_allclose(world_p, positions, rtol=0, atol=1e-9)
    # Joints without position channels sit at their offsets.
    np.testing.assert_array_equal(t[:, 1:], np.broadcast_to(walk.offsets[1:], t[:, 1:].shape))


def test_arrays_are_copies(walk):
    a = walk.positions()
    a[:] = 0
    assert np.abs(walk.positions()).max() > 1


def arrays_of(clip):
    return dict(names=clip.joint_names, parents=clip.parents, offsets=clip.offsets, rotations=clip.rotations(),
                translations=clip.translations(), frame_time=clip.frame_time, end_sites=clip.end_sites)


def test_from_arrays_gives_the_same_clip_and_poses(walk):
    again = synopsis.Clip.from_arrays(**arrays_of(walk), name=walk.path)
    assert again.path == walk.path and again.skeleton_path == ""
    assert again.joint_names == walk.joint_names and again.parents == walk.parents
    np.testing.assert_array_equal(again.positions(), walk.positions())
    np.testing.assert_array_equal(again.rotations(), walk.rotations())
    assert again.metres_per_unit == walk.metres_per_unit and again.rest_frame == walk.rest_frame
    for method in ("pose", "rmds"):
        a, b = synopsis.select(walk, poses=7, method=method), synopsis.select(again, poses=7, method=method)
        assert [(p.rank, p.frame, p.score) for p in a.poses] == [(p.rank, p.frame, p.score) for p in b.poses]


def test_from_arrays_root_positions_and_z_up():
    # A 3-joint chain standing along +z, walking along +x, rotations identity.
    frames = 40
    offsets = np.array([[0, 0, 0], [0, 0, 1.0], [0, 0, 1.0]])
    root = np.stack([np.linspace(0, 2, frames), np.zeros(frames), np.full(frames, 1.0)], axis=1)
    rotations = np.tile([1.0, 0, 0, 0], (frames, 3, 1))
    clip = synopsis.Clip.from_arrays(["hips", "spine", "head"], [-1, 0, 1], offsets, rotations, root, 1 / 30,
                                     end_sites=[(2, (0, 0, 0.3))], up="z", name="chain")
    assert clip.up == "+z" and clip.frame_count == frames and clip.path == "chain"
    p = clip.positions()
    # Turned Y-up: the chain stands along +y now, and the rotation keeps lengths.
    np.testing.assert_allclose(p[:, 2] - p[:, 0], np.tile([0, 2.0, 0], (frames, 1)), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(p[-1, 0] - p[0, 0]), 2.0, atol=1e-12)
    # Rotations that are not unit are normalised.
    scaled = synopsis.Clip.from_arrays(["hips", "spine", "head"], [-1, 0, 1], offsets, 3 * rotations, root, 1 / 30)
    np.testing.assert_allclose(scaled.rotations(), clip.rotations(), atol=1e-15)


def test_repr(walk):
    assert repr(walk) == f"<synopsis.Clip '{WALK}': 344 frames, 31 joints>"


def test_amc_with_its_asf_and_scale():
    amc, asf = MOCAP / "cmu_07_01_walk.amc", MOCAP / "cmu_07.asf"
    found, given = synopsis.load(amc), synopsis.load(str(amc), asf=asf)
    info = cli_json("info", amc, "--json")
    assert found.skeleton_path == info["skeleton"] == str(asf)
    assert found.joint_names == info["joints"] and found.frame_count == info["frames"]
    np.testing.assert_array_equal(found.positions(), given.positions())
    np.testing.assert_allclose(synopsis.load(amc, scale=2).positions(), 2 * found.positions(), rtol=1e-12, atol=1e-12)
