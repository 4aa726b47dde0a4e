# %% [markdown]
# # Key poses of a hop, from Python
#
# The bundled default clip (CMU 131_04: a walk, one hop, a stop) through the `synopsis` module:
# the key poses the CLI would pick, r_p over time with the picks marked (how far each pose stands
# out from its smoothed neighbourhood, Eq. 7 of the paper), and the picture `synopsis render`
# draws of them. Cells are `# %%` blocks (VS Code, Jupytext, Spyder); as a script:
#
#     PYTHONPATH=build/python /usr/bin/python3 examples/rp_curve.py
#
# Without a display (e.g. MPLBACKEND=Agg) the figures are saved to out/examples/ instead.

# %%
import os
import pathlib

import matplotlib
import matplotlib.pyplot as plt

import synopsis

ROOT = pathlib.Path(__file__).resolve().parents[1] if "__file__" in globals() else pathlib.Path.cwd()
clip = synopsis.load(ROOT / "scenes" / "clips" / "cmu_131_04_start_hop_stop.bvh")
print(clip, f"{clip.duration:.2f} s")

# %% [markdown]
# The CLI's default selection (`synopsis select CLIP --poses 7`): the pose method at 30 analysis
# frames a second. `r` is r_p before any pick, one value per analysis frame.

# %%
selection = synopsis.select(clip, poses=7)
for pose in selection.poses:
    print(pose)
times = selection.analysis_frames * clip.frame_time

# %%
figure, axes = plt.subplots(figsize=(10, 3.2), layout="constrained")
axes.plot(times, selection.r, color="#444444", linewidth=1.2, label="r_p before any pick")
for pose in selection.poses:
    r = selection.r[pose.index]
    axes.plot(pose.time, r, "o", color="#e8710a" if pose.rank == 1 else "#3465a4")
    axes.annotate(str(pose.rank), (pose.time, r), textcoords="offset points", xytext=(0, 6), ha="center")
axes.set_xlabel("time (s)")
axes.set_ylabel("r_p")
axes.set_title(f"{pathlib.Path(clip.path).name}: {len(selection.poses)} key poses by {selection.method} "
               f"(delta {selection.delta:.2f} s, gamma {selection.gamma:.2f} s), numbered by rank")
axes.legend(loc="upper left")

# %% [markdown]
# The picture of those poses, as `synopsis render CLIP --poses 7 --width 640 --height 360 --spp 8`
# draws it (the same pixels): `image` is the PNG's RGBA, and the AOVs come with it.

# %%
picture = synopsis.render(clip, poses=7, width=640, height=360, spp=8)
print(picture, "-", picture.layout_choice)
shown, axes = plt.subplots(figsize=(8, 4.5), layout="constrained")
axes.imshow(picture.image)
axes.set_axis_off()

# %%
if matplotlib.get_backend().lower() in [b.lower() for b in matplotlib.rcsetup.non_interactive_bk]:
    out = ROOT / "out" / "examples"
    os.makedirs(out, exist_ok=True)
    figure.savefig(out / "rp_curve.png", dpi=120)
    plt.imsave(out / "picture.png", picture.image)  # pixel for pixel
    print("wrote", out / "rp_curve.png", "and", out / "picture.png")
else:
    plt.show()
