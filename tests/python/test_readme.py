# The README's Python example, taken from the README itself (its "## Python" section's first
# python block), runs as written from the source folder and gives the CLI's labels: a change to
# the README that breaks it fails here.
import os
import re
import subprocess
import sys

import numpy as np

from conftest import SOURCE_DIR, cli_labels


def readme_example():
    with open(os.path.join(SOURCE_DIR, "README.md")) as f:
        readme = f.read()
    section = re.search(r"^## Python\n(.*?)(?=^## )", readme, re.S | re.M)
    assert section, "README.md has no '## Python' section"
    block = re.search(r"^```python\n(.*?)^```", section.group(1), re.S | re.M)
    assert block, "the README's Python section has no ```python block"
    return block.group(1)


def test_the_example_is_three_lines():
    lines = readme_example().strip().splitlines()
    assert len(lines) == 3 and lines[0] == "import grabcut3d", lines


def test_the_readme_example_runs_as_written(cli, tmp_path, monkeypatch):
    code = readme_example()
    # As a user runs it: a fresh interpreter in the source folder (PYTHONPATH=build/python, as
    # ctest sets it), nothing printed on stderr.
    run = subprocess.run([sys.executable, "-c", code], cwd=SOURCE_DIR, capture_output=True,
                         text=True)
    assert run.returncode == 0 and run.stderr == "", run.stderr
    # And what it computes: the CLI's labels of the prompt it names.
    monkeypatch.chdir(SOURCE_DIR)
    names = {}
    exec(compile(code, "README.md", "exec"), names)
    prompt = re.search(r'"([^"]+\.prompt\.json)"', code).group(1)
    labels = names["labels"]
    assert labels.dtype == np.uint8 and 0 < labels.sum() < len(labels)
    np.testing.assert_array_equal(labels, cli_labels(cli, "datasets/demo/scene.ply", prompt,
                                                     tmp_path))
