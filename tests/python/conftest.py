# What the Python tests share: the CLI and the source tree (ctest passes both), scenes made by
# `grabcut3d generate`, and the CLI's labels for a mesh and a prompt.
import os
import subprocess

import numpy as np
import pytest

SOURCE_DIR = os.environ.get("GRABCUT3D_SOURCE_DIR",
                            os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
DEMO = os.path.join(SOURCE_DIR, "datasets", "demo")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GRABCUT3D_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("GRABCUT3D_CLI names no grabcut3d program (ctest sets it)")
    return path


def run(*command):
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)


@pytest.fixture(scope="session")
def generated(cli, tmp_path_factory):
    """Generated scenes: (folder, number of objects) for two seeds, one with noise."""
    scenes = []
    for seed, noise in ((2, "0"), (4, "0.1")):
        out = tmp_path_factory.mktemp(f"scene_{seed}")
        run(cli, "generate", "--out", str(out), "--faces", "20000", "--objects", "3", "--seed",
            str(seed), "--noise", noise)
        scenes.append((str(out), 3))
    return scenes


def cli_labels(cli, mesh, prompt, tmp_path, *flags):
    """The labels `grabcut3d segment` writes, one per face."""
    out = os.path.join(str(tmp_path), "cli.labels.txt")
    run(cli, "segment", "--mesh", mesh, "--prompt", prompt, "--labels", out, *flags)
    return np.loadtxt(out, dtype=np.uint8)
