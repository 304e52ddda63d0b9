"""Every example under examples/python runs, and the tutorial of docs/python.md runs as written."""
import os
import re
import subprocess
import sys

import pathlib

import pytest
from conftest import SOURCE

import trispace

# The subprocesses import the package these tests import, wherever they run from.
PACKAGE_PARENT = str(pathlib.Path(trispace.__file__).resolve().parents[1])

EXAMPLES = sorted((SOURCE / "examples" / "python").glob("*.py"))


def run_python(args, cwd):
    env = dict(os.environ, MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join([PACKAGE_PARENT, os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, *map(str, args)], cwd=cwd, env=env, capture_output=True, text=True)
    assert done.returncode == 0, "{} failed:\n{}\n{}".format(args, done.stdout, done.stderr)
    return done.stdout


def test_there_are_the_three_examples():
    assert {p.name for p in EXAMPLES} >= {"beta_sweep.py", "custom_spline.py", "step_loop.py"}


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_example_runs(example, tmp_path):
    args = [example]
    if "--output" in example.read_text():
        args += ["-o", tmp_path]
    out = run_python(args, cwd=tmp_path)
    assert out.strip()
    for figure in re.findall(r"savefig\(out / \"([^\"]+)\"", example.read_text()):
        assert (tmp_path / figure).stat().st_size > 10000, figure


def test_beta_sweep_shows_the_avoidance_at_work(tmp_path):
    out = run_python([SOURCE / "examples" / "python" / "beta_sweep.py", "-o", tmp_path, "--betas", "0,0.01"],
                     cwd=tmp_path)
    rows = [line.split() for line in out.splitlines() if re.match(r"\s*[0-9.]+\s+(success|failure)", line)]
    # The paper's Table I: the twisted start fails without avoidance (row 2), succeeds with it (row 3).
    assert [r[1] for r in rows] == ["failure", "success"]


def test_the_tutorial_runs_as_written(tmp_path):
    text = (SOURCE / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 5
    script = tmp_path / "tutorial.py"
    script.write_text("\n".join(blocks))
    # As written: from the source tree, where the tutorial's relative paths point.
    run_python([script], cwd=SOURCE)
