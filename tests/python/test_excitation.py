"""trispace.excite: the same design as `trispace excite` for the same seed and options (its condition
number and its series), the experiment it writes, and located errors for settings that cannot work."""
import re

import pytest
from conftest import SOURCE, run_cli

import trispace

EXPERIMENT = SOURCE / "experiments" / "calibration" / "bmarm_identification.yaml"
# Few iterations: the test checks that Python and the CLI make the same design, not a good one.
OPTIONS = {"harmonics": 3, "period": 5, "iterations": 3, "max_speed": 1.5, "seed": 2}


def cli_options():
    args = []
    for key, value in OPTIONS.items():
        args += ["--" + key.replace("_", "-"), value]
    return args


def test_excite_matches_the_cli(tmp_path):
    done = run_cli("excite", EXPERIMENT, "-o", tmp_path / "cli.yaml", *cli_options())
    found = re.search(r"condition number (\S+) \(seeded start\) -> (\S+) on the design grid", done.stdout)
    assert found, done.stdout
    start, condition = float(found.group(1)), float(found.group(2))
    ex = trispace.Experiment.load(str(EXPERIMENT))
    design = trispace.excite(ex, output=str(tmp_path / "py.yaml"), **OPTIONS)
    # The CLI prints 4 significant digits.
    assert design["initial_condition"] == pytest.approx(start, rel=1e-3)
    assert design["condition"] == pytest.approx(condition, rel=1e-3)
    assert design["condition"] < design["initial_condition"]
    assert design["rank"] == 16
    assert design["a"].shape == design["b"].shape == (ex.model.n, OPTIONS["harmonics"])
    assert design["summary"] in done.stdout
    # The file written is the CLI's, line for line but the first (the command it names).
    cli = (tmp_path / "cli.yaml").read_text().splitlines()[1:]
    ours = (tmp_path / "py.yaml").read_text().splitlines()[1:]
    assert ours == cli
    assert trispace.Experiment.load(str(tmp_path / "py.yaml")).duration == pytest.approx(OPTIONS["period"])


def test_settings_that_cannot_work_are_located_errors():
    ex = trispace.Experiment.load(str(EXPERIMENT))
    with pytest.raises(trispace.ConfigError, match=r"harmonics must be at least 2"):
        trispace.excite(ex, harmonics=1, iterations=1)
    with pytest.raises(trispace.ConfigError, match=r"--method: expected pattern_search or pso, got 'newton'"):
        trispace.excite(ex, method="newton", iterations=1)
    # Nothing within a speed limit of 1e-4 rad/s: the search ends on a violation, as the CLI fails.
    with pytest.raises(trispace.ConfigError, match=r"no trajectory within the limits was found"):
        trispace.excite(ex, harmonics=2, period=5, iterations=1, max_speed=1e-4)
