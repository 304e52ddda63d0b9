"""tools/generate_chain.py: the committed generated models and experiments are what it writes,
and the chains have the structure docs/performance-scaling.md describes (checked from the YAML
files, not from the generator's own tables)."""

import math
import os
import subprocess
import sys

import yaml

ROOT = os.environ.get("TRISPACE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SIZES = [4, 8, 12, 24, 48]


def test_committed_files_are_regenerated_byte_for_byte(tmp_path):
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "generate_chain.py"), "-o", str(tmp_path / "m"),
                    "--experiments", str(tmp_path / "e")], check=True, capture_output=True)
    for n in SIZES:
        for generated, committed in ((tmp_path / "m", "models/generated"), (tmp_path / "e", "experiments/scaling")):
            with open(generated / f"chain_n{n}.yaml") as a, open(os.path.join(ROOT, committed, f"chain_n{n}.yaml")) as b:
                assert a.read() == b.read(), f"{committed}/chain_n{n}.yaml differs from tools/generate_chain.py's output"


def test_odd_or_small_sizes_are_refused(tmp_path):
    for n in ("5", "2"):
        r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "generate_chain.py"), n, "-o", str(tmp_path)],
                           capture_output=True, text=True)
        assert r.returncode == 2 and "even" in r.stderr


def load(n):
    with open(os.path.join(ROOT, "models", "generated", f"chain_n{n}.yaml")) as f:
        return yaml.safe_load(f)


def test_sizes_cables_and_inertias():
    for n in SIZES:
        model = load(n)
        dofs = sum(2 for link in model["links"] if link["joint"]["type"] == "UNIVERSAL_XY")
        assert dofs == n == 2 * len(model["links"])
        m = len(model["cables"])
        assert 3 * n <= m <= 4 * n, (n, m)
        for link in model["links"]:
            i = link["inertia"]
            a, b, c = i["xx"], i["yy"], i["zz"]
            assert a + b >= c and a + c >= b and b + c >= a  # a rigid body's principal moments
        for cable in model["cables"]:
            assert 0 < cable["f_min"] < cable["f_max"]


def crossings(model):
    """For every joint k (1-based link index), the cables whose path crosses it: a cable crosses
    joint k when one attachment is on a link below k (or the base) and a later one on k or above."""
    index = {"base": 0}
    for k, link in enumerate(model["links"], start=1):
        index[link["name"]] = k
    out = {k: [] for k in range(1, len(model["links"]) + 1)}
    for cable in model["cables"]:
        links = [index[a["link"]] for a in cable["attachments"]]
        for lo, hi in zip(links, links[1:]):
            for k in range(lo + 1, hi + 1):
                out[k].append(cable)
    return out


def test_every_joint_can_be_bent_every_way_with_positive_tensions():
    # At the straight pose a cable attached at angle a around the column pulls the joint about the
    # horizontal axis perpendicular to (cos a, sin a): the cables crossing a joint can bend it in
    # every direction with positive tensions when their angles leave no gap of pi or more.
    for n in SIZES:
        model = load(n)
        for k, cables in crossings(model).items():
            angles = sorted(math.atan2(c["attachments"][-1]["location"][1], c["attachments"][-1]["location"][0])
                            % (2 * math.pi) for c in cables)
            gaps = [b - a for a, b in zip(angles, angles[1:])] + [angles[0] + 2 * math.pi - angles[-1]]
            assert max(gaps) < math.pi - 1e-6, (n, k, angles)
            assert len(cables) >= 3


def test_experiments_start_at_the_tip():
    for n in SIZES:
        with open(os.path.join(ROOT, "experiments", "scaling", f"chain_n{n}.yaml")) as f:
            ex = yaml.safe_load(f)
        model = load(n)
        # Forward kinematics of the planar arc by hand: R_k = Rx(sum of the first k x angles).
        angle, tip = 0.0, [0.0, 0.0, 0.0]
        for link in model["links"]:
            angle += link["joint"]["q_initial"][0]
            length = link["end"][2]
            tip[1] -= length * math.sin(angle)
            tip[2] += length * math.cos(angle)
        assert all(abs(a - b) < 1e-9 for a, b in zip(ex["trajectory"]["centre"], tip)), (n, tip)
        assert ex["model"] == f"../../models/generated/chain_n{n}.yaml"
