#!/usr/bin/python3
"""Non-metric MDS of one 2,000 x 2,000 aspect matrix, synopsis against scikit-learn, in one run.

Run from the repository root, after building the benchmarks (any build folder):
    /usr/bin/python3 tests/bench/sklearn_mds_compare.py build-mds/mds_bench
Needs Debian's python3-sklearn (apt-get install python3-sklearn).

mds_bench --export writes the positions matrix of cmu_01_01 at 2,000 analysis frames, its
classical start and our result (defaults: tolerance 1e-6, at most 300 iterations). scikit-learn
then runs as asked, MDS(metric=False, n_components=6, dissimilarity='precomputed', n_init=1),
from its default random start; from our classical start; and from our start with its stopping
rule tightened (eps=1e-6, max_iter=300, as ours), since its default eps=1e-3 stops it early.

Every configuration is scored here the same two ways, so no program grades itself:
  primary    Kruskal stress-1 with Kruskal's primary ties (synopsis's definition): the pairs
             i < j sorted by (delta, e), e isotonic-regressed in that order,
             sqrt(sum (fit - e)^2 / sum e^2)
  secondary  the same with the raw matrix as the isotonic regression's x, tied deltas sharing
             one fit value (sklearn.isotonic, as scikit-learn's MDS fits its disparities)
Both are scale-free: they judge the shape of a configuration, not its size.
"""
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from sklearn.isotonic import IsotonicRegression
from sklearn.manifold import MDS


def upper(m):
    i, j = np.triu_indices(m.shape[0], 1)
    return m[i, j]


def distances(x):
    x = x.astype(np.float64)
    g = x @ x.T
    sq = np.diag(g)
    return np.sqrt(np.maximum(sq[:, None] + sq[None, :] - 2 * g, 0.0))


def stress_primary(delta, x):
    d, e = upper(delta).astype(np.float64), upper(distances(x))
    order = np.lexsort((e, d))  # by delta, ties by e
    fit = IsotonicRegression().fit_transform(np.arange(e.size), e[order])
    return float(np.sqrt(np.sum((fit - e[order]) ** 2) / np.sum(e ** 2)))


def stress_secondary(delta, x):
    d, e = upper(delta).astype(np.float64), upper(distances(x))
    fit = IsotonicRegression().fit_transform(d, e)
    return float(np.sqrt(np.sum((fit - e) ** 2) / np.sum(e ** 2)))


def main():
    bench = Path(sys.argv[1] if len(sys.argv) > 1 else "build/mds_bench")
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder)
        subprocess.run([str(bench), "--export", str(out)], check=True)
        delta = np.load(out / "delta.npy").astype(np.float64)
        start = np.load(out / "start.npy").astype(np.float64)
        ours = np.load(out / "ours.npy")
        info = json.loads((out / "ours.json").read_text())

    rows = [("synopsis (classical start)", info["seconds"], info["iterations"], ours)]
    runs = (("scikit-learn (random start)", None, {}), ("scikit-learn (our start)", start, {}),
            ("scikit-learn (our start, eps 1e-6)", start, {"eps": 1e-6, "max_iter": 300}))
    for label, init, tighter in runs:
        mds = MDS(metric=False, n_components=6, dissimilarity="precomputed", n_init=1, random_state=0,
                  normalized_stress=False, **tighter)
        t0 = time.perf_counter()
        x = mds.fit_transform(delta, init=init)
        rows.append((label, time.perf_counter() - t0, mds.n_iter_, x))

    print(f"N = {delta.shape[0]}, d = 6; synopsis on {info['threads']} threads, its classical start "
          f"{info['start_seconds']:.2f} s of its time; its own stress-1 {info['stress']:.6f}")
    print(f"{'':36} {'seconds':>8} {'iterations':>10} {'ms/iteration':>12} {'stress-1 primary':>17} {'secondary':>10}")
    for label, seconds, iterations, x in rows:
        print(f"{label:36} {seconds:8.2f} {iterations:10d} {1000 * seconds / iterations:12.1f} "
              f"{stress_primary(delta, x):17.6f} {stress_secondary(delta, x):10.6f}")
    ms = [1000 * r[1] / r[2] for r in rows]
    print(f"per iteration synopsis is {min(ms[1:]) / ms[0]:.0f}x to {max(ms[1:]) / ms[0]:.0f}x faster; "
          f"against the tightened run, {rows[3][1] / rows[0][1]:.0f}x in total")


if __name__ == "__main__":
    main()
