# synopsis.render and render_scene: the CLI's picture, byte for byte, and its AOVs.
import json
import threading
import time

import numpy as np
import pytest

import synopsis
from conftest import SMALL, WALK, run_cli
from png_reader import read_png

SMALL_FLAGS = ["--width", SMALL["width"], "--height", SMALL["height"], "--spp", SMALL["spp"]]


@pytest.fixture(scope="module")
def picture(walk, tmp_path_factory):
    """The default style at a small size, written by the module and by the CLI."""
    folder = tmp_path_factory.mktemp("render")
    ours = synopsis.render(walk, **SMALL, output=folder / "module.png")
    run_cli("render", WALK, "-o", folder / "cli.png", *SMALL_FLAGS)
    return ours, folder


def test_the_png_is_the_clis(picture):
    ours, folder = picture
    assert (folder / "module.png").read_bytes() == (folder / "cli.png").read_bytes()


def test_the_pixels_are_the_pngs(picture):
    ours, folder = picture
    pixels, _ = read_png(folder / "cli.png")
    assert ours.image.shape == (90, 160, 4) and ours.image.dtype == np.uint8
    assert (ours.width, ours.height) == (160, 90)
    np.testing.assert_array_equal(ours.image[..., :3], pixels)
    assert np.all(ours.image[..., 3] == 255)


def test_aovs(picture, walk):
    ours, _ = picture
    shown = {p["frame"]: p["rank"] for p in ours.poses}
    assert ours.style == "auto" and ours.layout_choice.startswith(("strobe", "expanded"))
    assert ours.report["width"] == 160 and ours.report["clip"] == WALK
    assert len(shown) == len(ours.report["poses"]) >= 3
    hit = ours.id >= 0
    assert hit.any() and set(np.unique(ours.id[hit])) <= set(shown)
    for frame, rank in shown.items():  # every pixel of a pose carries its rank
        assert np.all(ours.rank[ours.id == frame] == rank)
    assert np.all(ours.rank[~hit] == -1)
    floor_or_figure = np.isfinite(ours.depth)
    assert np.all(floor_or_figure[hit]) and np.all(ours.depth[floor_or_figure] > 0)
    lengths = np.linalg.norm(ours.normal, axis=-1)
    np.testing.assert_allclose(lengths[floor_or_figure], 1, atol=1e-4)
    assert np.all(lengths[~floor_or_figure] == 0)
    assert ours.rgba.dtype == np.float32 and ours.rgba.shape == (90, 160, 4)
    assert ours.mask.dtype == np.uint64 and np.all(ours.mask[hit] != 0)


def test_threads_give_the_same_bytes(walk):
    one = synopsis.render(walk, **SMALL, threads=1)
    two = synopsis.render(walk, **SMALL, threads=2)
    np.testing.assert_array_equal(one.image, two.image)
    np.testing.assert_array_equal(one.rgba, two.rgba)


def test_a_page_and_alpha_equal_the_cli(walk, tmp_path):
    # A strip is a composed page (panels, borders, captions drawn by cairo); alpha keeps RGBA.
    ours = synopsis.render(walk, style="strip", poses=3, width=360, height=140, spp=1, alpha=True,
                           output=tmp_path / "module.png")
    run_cli("render", WALK, "-o", tmp_path / "cli.png", "--style", "strip", "--poses", 3, "--width", 360,
            "--height", 140, "--spp", 1, "--alpha")
    assert (tmp_path / "module.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    pixels, _ = read_png(tmp_path / "cli.png")
    np.testing.assert_array_equal(ours.image, pixels)
    assert ours.image[0, 0, 3] == 0  # the margin is transparent
    assert [p["panel"] for p in ours.poses] == [0, 1, 2]


def test_an_in_memory_clip_renders_as_its_file(walk):
    again = synopsis.Clip.from_arrays(walk.joint_names, walk.parents, walk.offsets, walk.rotations(),
                                      walk.translations(), walk.frame_time, end_sites=walk.end_sites,
                                      name=walk.path)
    np.testing.assert_array_equal(synopsis.render(again, **SMALL).image, synopsis.render(walk, **SMALL).image)


def test_render_scene(tmp_path):
    scene = tmp_path / "walk.json"
    scene.write_text(json.dumps({"clip": WALK, "style": {"name": "plain"}, "selection": {"poses": 3},
                                 "image": {"width": 128, "height": 72, "spp": 1}, "output": "scene.png"}))
    ours = synopsis.render_scene(scene, output=tmp_path / "module.png")
    run_cli("render", scene, "-o", tmp_path / "cli.png")
    assert (tmp_path / "module.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert ours.style == "plain" and len(ours.poses) == 3 and ours.layout_choice is None
    assert not (tmp_path / "scene.png").exists()  # output=None writes nothing, True the scene's own
    synopsis.render_scene(scene, output=True)
    assert (tmp_path / "scene.png").read_bytes() == (tmp_path / "cli.png").read_bytes()


def test_the_gil_is_released_while_rendering(walk):
    # While the render runs on another thread, this one keeps ticking. Were the GIL held, no tick
    # could land in the middle of the call, however slow the machine.
    ticks, span = [], {}

    def work():
        span["start"] = time.monotonic()
        synopsis.render(walk, width=320, height=180, spp=4, threads=1)
        span["end"] = time.monotonic()

    worker = threading.Thread(target=work)
    worker.start()
    while worker.is_alive():
        ticks.append(time.monotonic())
        time.sleep(0.002)
    worker.join()
    start, end = span["start"], span["end"]
    middle = [t for t in ticks if start + 0.2 * (end - start) < t < end - 0.2 * (end - start)]
    assert end - start > 0.05 and len(middle) >= 3, (end - start, len(ticks), len(middle))
