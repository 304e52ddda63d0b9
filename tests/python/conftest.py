"""Shared fixtures of the Python tests: where the source tree and the CLI are (ctest sets
TRISPACE_SOURCE_DIR and TRISPACE_CLI; by hand they are found from this file), and running the CLI."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("TRISPACE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = pathlib.Path(os.environ.get("TRISPACE_CLI", SOURCE / "build" / "apps" / "trispace" / "trispace"))
CASPR = SOURCE.parent / "shared" / "reference-models" / "caspr"


def run_cli(*args, check=True):
    """Runs the trispace CLI; returns the completed process (stdout and stderr as text)."""
    done = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError("trispace {} failed ({}):\n{}".format(" ".join(map(str, args)), done.returncode,
                                                                 done.stderr))
    return done


def cli_json(*args):
    return json.loads(run_cli(*args).stdout)


def cli_error(*args):
    """The message the CLI prints for a load error ("trispace: <message>")."""
    done = run_cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    return done.stderr.strip().removeprefix("trispace: ")


@pytest.fixture
def source():
    return SOURCE


def caspr_model(name):
    path = CASPR / name
    if not path.is_dir():
        pytest.skip("the CASPR reference models are not at {} (../shared absent)".format(CASPR))
    return path
