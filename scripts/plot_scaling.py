#!/usr/bin/python3
"""Time against robot size: plot_scaling.py JSON [JSON ...] [-o docs/scaling.png] [--fit-from N].

Reads Google Benchmark --benchmark_out JSON files of bench_scaling (scaling/<what>/chain_n<N>
and scaling/<what>/neck_head) and bench_model (modelUpdate/chain_n<N>, mujoco/chain_n<N>), and
draws the time of each quantity against n, log-log, one line per quantity over the generated
chains, the 8S neck (n = 24, m = 76) as a lone marker. For each line it fits time = c n^k by least
squares in log-log over the chains with n >= --fit-from (default 12: the small ones are dominated
by fixed costs) and prints a table of the times and the exponents k (also in the legend).

Exit codes: 0 figure written, 2 no usable rows.
"""

import argparse
import json
import math
import re
import sys

UNIT = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
# CPU time, not wall time: on a shared machine the wall time also counts waiting for a core.
TIME_KEY = "cpu_time"
# Row prefixes -> legend labels, in drawing order.
SERIES = [
    ("scaling/modelUpdate", "model update (run states)"),
    ("modelUpdate", "model update (bench_model, random states)"),
    ("mujoco", "MuJoCo, same quantities (bench_model)"),
    ("scaling/qpWarm", "QP, warm start"),
    ("scaling/qpCold", "QP, cold start"),
    ("scaling/controlStep", "control step"),
    ("scaling/controlStepWithK", "control step with K(q) monitored"),
]
ROW = re.compile(r"^(?P<what>.+)/(?P<robot>chain_n(?P<n>\d+)|neck_head|Neck8S)$")


def read_rows(paths):
    rows = {}  # (prefix, robot) -> (n, microseconds)
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        for b in data.get("benchmarks", []):
            # A plain run, or the median of repetitions (--benchmark_repetitions), which wins.
            median = b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median"
            if b.get("error_occurred") or not (median or b.get("run_type", "iteration") == "iteration"):
                continue
            m = ROW.match(b.get("run_name", b["name"]))
            if not m:
                continue
            robot = "neck" if m.group("robot") in ("neck_head", "Neck8S") else m.group("robot")
            n = int(m.group("n")) if m.group("n") else 24
            us = b[TIME_KEY] * UNIT[b.get("time_unit", "ns")]
            if median or (m.group("what"), robot) not in rows:
                rows[(m.group("what"), robot)] = (n, us)
    return rows


def fit(points):
    """k, c of time = c n^k (least squares in log-log); None for fewer than 2 points."""
    if len(points) < 2:
        return None
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    k = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return k, math.exp(my - k * mx)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", nargs="+")
    parser.add_argument("-o", "--output", default="docs/scaling.png")
    parser.add_argument("--fit-from", type=int, default=12, help="fit the exponent over chains with n >= this")
    args = parser.parse_args(argv)
    rows = read_rows(args.json)
    if not rows:
        print("plot_scaling.py: no scaling rows in " + ", ".join(args.json), file=sys.stderr)
        return 2

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    sizes = sorted({n for (_, robot), (n, _) in rows.items() if robot != "neck"})
    print("CPU time per call, us" + "".join(f"{'n=' + str(n):>10}" for n in sizes) + f"{'neck':>10}   exponent k (n >= {args.fit_from})")
    for prefix, label in SERIES:
        chain = sorted(v for (what, robot), v in rows.items() if what == prefix and robot != "neck")
        if not chain:
            continue
        k = fit([p for p in chain if p[0] >= args.fit_from])
        text = f"{label}" + (f", ~n^{k[0]:.2f}" if k else "")
        line, = ax.loglog([n for n, _ in chain], [t for _, t in chain], "o-", label=text)
        neck = rows.get((prefix, "neck"))
        if neck:
            ax.loglog([neck[0]], [neck[1]], "*", markersize=12, color=line.get_color())
        by_n = dict(chain)
        cells = "".join(f"{by_n[n]:10.2f}" if n in by_n else f"{'':>10}" for n in sizes)
        print(f"{prefix:<18}{cells}{(neck[1] if neck else float('nan')):10.2f}   {k[0]:.2f}" if k else f"{prefix:<18}{cells}")
    ax.set_xlabel("n (joint coordinates); chains have m = 3.5 n - 2 cables")
    ax.set_ylabel("CPU time per call (us)")
    ax.set_title("Cost against robot size (generated chains; star: the 8S neck, n = 24, m = 76)")
    ax.set_xticks(sizes)
    ax.set_xticklabels([str(n) for n in sizes])
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
