# Shared fixtures of the Python module's tests: where the repository and the CLI binary are, and
# the CLI run as a subprocess, whose answers the module's must equal.
#
# ctest sets SYNOPSIS_SOURCE_DIR, SYNOPSIS_BINARY and PYTHONPATH (CMakeLists.txt); by hand:
#   PYTHONPATH=build/python /usr/bin/python3 -B -m pytest -p no:cacheprovider tests/python
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("SYNOPSIS_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("SYNOPSIS_BINARY", SOURCE / "build" / "synopsis"))
MOCAP = SOURCE / "tests" / "data" / "mocap"
WALK = str(MOCAP / "cmu_02_01_walk.bvh")  # 344 frames at 120 fps, frame 0 a T-pose

# Small pictures: the whole suite stays within seconds.
SMALL = {"width": 160, "height": 90, "spp": 2}


def run_cli(*args, expect=0):
    """Runs build/synopsis; returns its CompletedProcess (text), checking the exit code."""
    if not BINARY.exists():
        pytest.fail(f"{BINARY}: no CLI binary to compare with (build the synopsis target, or set SYNOPSIS_BINARY)")
    done = subprocess.run([str(BINARY), *map(str, args)], capture_output=True, text=True)
    assert done.returncode == expect, done.stderr
    return done


def cli_json(*args):
    return json.loads(run_cli(*args).stdout)


def cli_error(*args):
    """The one line the CLI prints for bad input (exit code 2)."""
    return run_cli(*args, expect=2).stderr.rstrip("\n")


@pytest.fixture(scope="session")
def walk():
    import synopsis

    return synopsis.load(WALK)
