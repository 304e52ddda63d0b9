"""scripts/plot_scaling.py: reads Google Benchmark JSON (plain runs and medians), fits the
exponent of time = c n^k over the chains, and draws the figure."""

import json
import os
import subprocess
import sys

ROOT = os.environ.get("TRISPACE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(ROOT, "scripts", "plot_scaling.py")


def bench(name, us, run_type="iteration", aggregate=None):
    b = {"name": name + (f"_{aggregate}" if aggregate else ""), "run_name": name, "run_type": run_type,
         "real_time": 9e9, "cpu_time": us, "time_unit": "us"}
    if aggregate:
        b["aggregate_name"] = aggregate
    return b


def test_exponents_from_known_powers(tmp_path):
    rows = []
    for n in (4, 8, 12, 24, 48):
        rows.append(bench(f"scaling/qpWarm/chain_n{n}", 0.5 * n ** 3))       # k = 3
        rows.append(bench(f"modelUpdate/chain_n{n}", 2.0 * n ** 2, "aggregate", "median"))  # k = 2
        rows.append(bench(f"modelUpdate/chain_n{n}", 1e6, "aggregate", "stddev"))  # ignored
    rows.append(bench("scaling/qpWarm/neck_head", 123.0))
    rows.append(bench("mujoco/chain_n48", 1.0) | {"error_occurred": True})  # skipped rows are left out
    path = tmp_path / "b.json"
    path.write_text(json.dumps({"benchmarks": rows}))
    png = tmp_path / "s.png"
    r = subprocess.run([sys.executable, SCRIPT, str(path), "-o", str(png)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = {line.split()[0]: line.split() for line in r.stdout.splitlines() if line.strip()}
    assert lines["scaling/qpWarm"][-1] == "3.00"
    assert lines["modelUpdate"][-1] == "2.00"
    assert lines["scaling/qpWarm"][-2] == "123.00"  # the neck column
    assert "mujoco" not in lines
    assert png.stat().st_size > 10000


def test_no_rows_is_an_error(tmp_path):
    path = tmp_path / "b.json"
    path.write_text(json.dumps({"benchmarks": [bench("other/thing", 1.0)]}))
    r = subprocess.run([sys.executable, SCRIPT, str(path), "-o", str(tmp_path / "s.png")], capture_output=True, text=True)
    assert r.returncode == 2 and "no scaling rows" in r.stderr
