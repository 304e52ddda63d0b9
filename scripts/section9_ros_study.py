#!/usr/bin/env python3
"""Section IX over ROS 1 on the drives robot (issue 26; docs/reproduction.md, "Section IX over ROS
on the drives robot (issue 26)").

Each phase is one trial session in real time: roscore on a free loopback port, the virtual robot
(`trispace virtual-robot experiments/hardware/bmarm_helix_drives.yaml`) in its own process, and
`trispace run ... --robot ros --trials N [--learn]`; all three are started and stopped here (on
exit, error or signal too). Every phase has the same motion capture on the robot (0.2 mm, 100 Hz,
5 ms late; not fused: the estimator is the finite difference, so the controller and its estimate
are those of the winch encoders alone); it is what judges the encoders-only sessions, since over
ROS the run's own P_E is the estimate's (the controller has no truth).

  floor           FLOOR trials at theta0: the noise floor (encoders only; the mocap judges)
  learn_encoders  TRIALS trials, PSO (the file's: 6 particles x 15 iterations = 90), P_E from the estimate
  learn_mocap     the same with P_E from the motion capture (learning.tracking_error: mocap)
  ff              FF trials at theta0 with winch.force_feedforward: true (against the floor's length commands)
  star_encoders, star_mocap   REPEATS trials at the theta* of the learning session of that name
  report          no run: the table from the phases' directories
  figure          no run: docs/section9_ros.png from the phases' directories (P per trial on the floor's
                  scale, judged by the motion capture, beside the floor's band and the theta* repeats)

  scripts/section9_ros_study.py build/apps/trispace/trispace [--out /tmp/ros9] [--only PHASE ...]

Per trial it reads the log: P_E from the estimate (the log's x over ROS) and from the motion
capture (||x_d - mocap||_F, the frame held between frames), max ||e|| by each, the commanded
forces a* and the load cells' tensions (and the share of steps with a cable under 1 N, i.e. slack
within five times the cells' 0.2 N noise), and from learn.json the loop's deadline misses and
the feedback's age; from the virtual robot's --stats its tick jitter and latency.
"""
import argparse
import csv
import json
import math
import os
import signal
import socket
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXPERIMENT = os.path.join(ROOT, "experiments", "hardware", "bmarm_helix_drives.yaml")
MOCAP = "robot.mocap={noise_std: 0.0002, rate: 100, latency: 0.005}"
SLACK_N = 1.0

children = []  # (name, Popen), stopped in reverse on exit


def stop_children():
    while children:
        name, p = children.pop()
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def on_signal(signum, frame):
    stop_children()
    sys.exit(128 + signum)


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def phase_sets(name, star=None):
    """The --set overrides of a phase, and whether it learns."""
    if name == "floor":
        return [MOCAP], False
    if name == "learn_encoders":
        return [MOCAP], True
    if name == "learn_mocap":
        return [MOCAP, "learning.tracking_error=mocap"], True
    if name == "ff":
        return [MOCAP, "robot.winch.force_feedforward=true"], False
    if name.startswith("star_"):
        d = ", ".join(repr(v) for v in star[:-2])
        return [MOCAP, f"control.d=[{d}]", f"control.alpha={math.exp(star[-2])!r}",
                f"control.beta={math.exp(star[-1])!r}"], False
    raise ValueError(name)


def ros_session(cli, out, sets, trials, learn, max_age, attempts=4):
    """One session over ROS into `out`; resumed (with a fresh roscore and robot) when the session is
    interrupted (exit 4: feedback lost, which a stall of this shared VM can cause). Returns the
    commands run and the interruptions."""
    os.makedirs(out, exist_ok=True)
    commands, interruptions = [], []
    for attempt in range(attempts):
        port = free_port()
        env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1",
                   ROS_HOME=os.path.join(out, "ros_home"))
        os.makedirs(env["ROS_HOME"], exist_ok=True)
        ns = f"/section9_{port}"
        tag = f"_{attempt}" if attempt else ""
        core = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=open(os.path.join(out, f"roscore{tag}.log"), "w"),
                                stderr=subprocess.STDOUT, start_new_session=True)
        children.append(("roscore", core))
        for _ in range(100):
            if subprocess.run(["rosnode", "list"], env=env, capture_output=True).returncode == 0:
                break
            time.sleep(0.2)
        vr_cmd = [cli, "virtual-robot", EXPERIMENT, "--ns", ns, "--stats", os.path.join(out, f"virtual_robot{tag}.json")]
        for s in sets:
            vr_cmd += ["--set", s]
        vr = subprocess.Popen(vr_cmd, env=env, stdout=open(os.path.join(out, f"virtual_robot{tag}.log"), "w"),
                              stderr=subprocess.STDOUT)
        children.append(("virtual-robot", vr))
        time.sleep(3)
        cmd = [cli, "run", EXPERIMENT, "--robot", "ros", "--ns", ns, "--trials", str(trials), "-o", out]
        if learn:
            cmd.append("--learn")
        if max_age:
            cmd += ["--max-feedback-age", str(max_age)]
        if attempt:
            cmd += ["--resume", out]
        for s in sets:
            cmd += ["--set", s]
        commands.append(cmd)
        with open(os.path.join(out, f"run{tag}.log"), "w") as log:
            code = subprocess.run(cmd, env=env, stdout=log, stderr=subprocess.STDOUT).returncode
        stop_children()
        if code == 0 or code == 3:
            return commands, interruptions
        with open(os.path.join(out, f"run{tag}.log")) as f:
            tail = f.read()[-600:]
        interruptions.append({"exit": code, "tail": tail})
        if code != 4:
            break
    sys.exit(f"section9_ros_study: {' '.join(commands[-1])} exited {code}:\n{tail}")


def columns(header, prefix):
    return [i for i, h in enumerate(header) if h.startswith(prefix)]


def trial_log(path):
    """What the log of one trial says: P_E from the estimate and from the motion capture, max
    ||e|| by each, the commanded forces and the load cells' tensions."""
    with open(path) as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    xd, x, mc = columns(header, "xd_"), columns(header, "x_"), columns(header, "mocap_")
    fc, tm = columns(header, "f_"), columns(header, "tm_")
    se = sm = 0.0
    emax = mmax = 0.0
    fmin, fmax, tmin, tmax = math.inf, -math.inf, math.inf, -math.inf
    slack = frames = 0
    last = None
    for r in rows:
        v = [float(r[i]) for i in xd]
        e = math.sqrt(sum((a - float(r[i])) ** 2 for a, i in zip(v, x)))
        m = [float(r[i]) for i in mc]
        if all(math.isfinite(c) for c in m):
            frames += 1 if m != last else 0  # a new frame reached the controller (over ROS: NS/mocap)
            last = m
            em = math.sqrt(sum((a - b) ** 2 for a, b in zip(v, m)))
        else:
            em = e  # before the first frame: the estimate's (as the learning does)
        se += e * e
        sm += em * em
        emax, mmax = max(emax, e), max(mmax, em)
        f = [float(r[i]) for i in fc]
        fmin, fmax = min(fmin, min(f)), max(fmax, max(f))
        t = [float(r[i]) for i in tm]
        if t and all(math.isfinite(c) for c in t):
            tmin, tmax = min(tmin, min(t)), max(tmax, max(t))
            slack += 1 if min(t) < SLACK_N else 0
    return {"steps": len(rows), "PE_est": math.sqrt(se), "PE_mocap": math.sqrt(sm), "max_e_est": emax,
            "max_e_mocap": mmax, "f_min": fmin, "f_max": fmax, "t_min": tmin, "t_max": tmax,
            "slack_share": slack / max(1, len(rows)), "mocap_frames": frames}


def analyse(out):
    with open(os.path.join(out, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "learn.json")) as f:
        session = json.load(f)
    per = {t["trial"]: t for t in session.get("trials", [])}
    trials = []
    for r in rows:
        k = int(r["trial"])
        t = {"trial": k, "iteration": int(r["iteration"]), "success": r["success"] == "1", "P_E": float(r["P_E"]),
             "P_C": float(r["P_C"]), "P_D": float(r["P_D"]), "failure": r.get("failure_reason", ""),
             "theta": [float(r[c]) for c in r if c.startswith("theta_")], "step_max_us": float(r["step_max_us"])}
        log = os.path.join(out, f"trial_{k:03d}", "log.csv")
        if os.path.exists(log):
            t.update(trial_log(log))
        t["loop"] = per.get(k, {}).get("loop")
        trials.append(t)
    robot = []
    for name in sorted(os.listdir(out)):
        if name.startswith("virtual_robot") and name.endswith(".json"):
            with open(os.path.join(out, name)) as f:
                robot.append(json.load(f))
    return {"trials": trials, "theta_star": session.get("theta_star"), "P0": session.get("P0"),
            "P_star": session.get("P_star"), "normalisers": session.get("normalisers"),
            "theta0_trials": session.get("theta0_trials"), "virtual_robot": robot}


def stats(values):
    values = [v for v in values if v is not None and math.isfinite(v)]
    n = len(values)
    if n == 0:
        return {"n": 0}
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return {"n": n, "mean": mean, "sd": sd, "min": min(values), "max": max(values)}


def run_phase(a, name, results):
    out = os.path.join(a.out, name)
    star = None
    if name.startswith("star_"):
        session = results.get("learn_" + name[5:]) or analyse(os.path.join(a.out, "learn_" + name[5:]))
        star = session["theta_star"]
    sets, learn = phase_sets(name, star)
    n = {"floor": a.floor, "learn_encoders": a.trials, "learn_mocap": a.trials, "ff": a.ff}.get(name, a.repeats)
    t0 = time.time()
    commands, interruptions = ros_session(a.cli, out, sets, n, learn, a.max_feedback_age)
    res = analyse(out)
    res["commands"] = [" ".join(c) for c in commands]
    res["interruptions"] = interruptions
    res["wall_time_s"] = time.time() - t0
    with open(os.path.join(out, "analysis.json"), "w") as f:
        json.dump(res, f, indent=1)
    return res


def fmt(s, scale=1.0, digits=4):
    if s.get("n", 0) == 0:
        return "-"
    return (f"{s['mean'] * scale:.{digits}g} +- {s['sd'] * scale:.2g} ({s['min'] * scale:.{digits}g}-"
            f"{s['max'] * scale:.{digits}g}, {s['n']})")


def report(a):
    res = {}
    for name in ["floor", "learn_encoders", "learn_mocap", "ff", "star_encoders", "star_mocap"]:
        path = os.path.join(a.out, name, "analysis.json")
        if os.path.exists(path):
            with open(path) as f:
                res[name] = json.load(f)
        elif os.path.exists(os.path.join(a.out, name, "trials.csv")):
            res[name] = analyse(os.path.join(a.out, name))  # a session still running, or stopped
    floor = res.get("floor")
    print("| phase | trials (failed) | P_E estimate | P_E mocap | max ||e|| mocap (mm) | a* (N) | load cells (N) | slack steps | deadline misses | feedback age max (ms) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, r in res.items():
        ok = [t for t in r["trials"] if t["success"] and "PE_est" in t]
        failed = sum(1 for t in r["trials"] if not t["success"])
        loops = [t["loop"] for t in r["trials"] if t.get("loop")]
        misses = sum(l["deadline_misses"] for l in loops) if loops else "-"
        age = max(l["feedback_age_max_us"] for l in loops) / 1e3 if loops else float("nan")
        print(f"| {name} | {len(r['trials'])} ({failed}) | {fmt(stats([t['PE_est'] for t in ok]))} | "
              f"{fmt(stats([t['PE_mocap'] for t in ok]))} | {fmt(stats([t['max_e_mocap'] for t in ok]), 1e3, 3)} | "
              f"{min((t['f_min'] for t in ok), default=math.nan):.1f}-{max((t['f_max'] for t in ok), default=math.nan):.1f} | "
              f"{min((t['t_min'] for t in ok), default=math.nan):.1f}-{max((t['t_max'] for t in ok), default=math.nan):.1f} | "
              f"{fmt(stats([t['slack_share'] for t in ok]), 1, 2)} | {misses} | {age:.1f} |")
    # P under the floor's theta0 means (P_E by the judge named, P_C of the commands): the learning's
    # gain read against the floor's spread.
    if floor:
        fo = [t for t in floor["trials"] if t["success"] and "PE_est" in t]
        for judge in ["PE_est", "PE_mocap"]:
            e0 = stats([t[judge] for t in fo])["mean"]
            c0 = stats([t["P_C"] for t in fo])["mean"]
            print(f"\nP = {judge}/{e0:.5g} + P_C/{c0:.5g} (the floor's theta0 means):")
            for name, r in res.items():
                ok = [t for t in r["trials"] if t["success"] and judge in t]
                P = [t[judge] / e0 + t["P_C"] / c0 for t in ok]
                if not P:
                    continue
                best = min(range(len(P)), key=lambda i: P[i])
                line = f"  {name}: {fmt(stats(P))}"
                if name.startswith("learn_"):
                    line += f"; trial 0 {P[0]:.4f}, best trial {ok[best]['trial']} {P[best]:.4f}"
                    line += f"; last 12 {fmt(stats(P[-12:]))}"
                print(line)
    for name, r in res.items():
        if name.startswith("learn_"):
            print(f"\n{name}: P0 {r['P0']}, P* {r['P_star']}, theta* {r['theta_star']}, normalisers {r['normalisers']}")
        for vr in r.get("virtual_robot", []):
            print(f"  {name} virtual robot: " + json.dumps({k: vr[k] for k in list(vr)[:12]}))
        if r.get("interruptions"):
            print(f"  {name} interrupted {len(r['interruptions'])} times: " + "; ".join(i["tail"][-200:] for i in r["interruptions"]))
        if r.get("wall_time_s"):
            print(f"  {name}: {r['wall_time_s']:.0f} s of wall time")


def figure(a, path=os.path.join(ROOT, "docs", "section9_ros.png")):
    """P per trial of both learning sessions, judged by the motion capture under the floor's theta0
    means (so theta0 averages 2), beside the floor's mean +- 2 sd and each session's theta* repeats:
    a learning gain is what stays below the band when theta* is repeated, not the session's best."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def load(name):
        with open(os.path.join(a.out, name, "analysis.json")) as f:
            return json.load(f)

    floor = [t for t in load("floor")["trials"] if t["success"] and "PE_mocap" in t]
    e0 = stats([t["PE_mocap"] for t in floor])["mean"]
    c0 = stats([t["P_C"] for t in floor])["mean"]
    score = lambda t: t["PE_mocap"] / e0 + t["P_C"] / c0
    fs = stats([score(t) for t in floor])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, name, title in [(axes[0], "encoders", "PSO, P_E from the winch encoders"),
                            (axes[1], "mocap", "PSO, P_E from the motion capture")]:
        learn = [t for t in load("learn_" + name)["trials"] if "PE_mocap" in t]
        ok = [t for t in learn if t["success"]]
        bad = [t for t in learn if not t["success"]]
        ax.axhspan(fs["mean"] - 2 * fs["sd"], fs["mean"] + 2 * fs["sd"], color="0.85", label="theta0 floor, mean +- 2 sd (12)")
        ax.axhline(fs["mean"], color="0.5", lw=0.8)
        ax.plot([t["trial"] for t in ok], [score(t) for t in ok], "o", ms=3, color="C0", label="trials (by the motion capture)")
        if bad:
            ax.plot([t["trial"] for t in bad], [min(score(t), 6.0) for t in bad], "x", color="C3", label="failed (0.1 m bound)")
        star = [t for t in load("star_" + name)["trials"] if t["success"] and "PE_mocap" in t]
        x0 = len(learn) + 4
        ax.plot([x0 + i for i in range(len(star))], [min(score(t), 6.0) for t in star], "s", ms=4, color="C2",
                label=f"theta* repeated ({len(star)})")
        ax.set_title(title)
        ax.set_xlabel("trial")
        ax.set_ylim(1.4, 6.0)
        ax.legend(fontsize=7, loc="upper right")
    axes[0].set_ylabel("P on the floor's scale (theta0 = 2; clipped at 6)")
    fig.suptitle("Section IX over ROS, drives robot: learning judged by the motion capture against the theta0 floor")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("--out", default="results/section9_ros")
    ap.add_argument("--floor", type=int, default=12)
    ap.add_argument("--trials", type=int, default=90)
    ap.add_argument("--ff", type=int, default=4)
    ap.add_argument("--repeats", type=int, default=6)
    ap.add_argument("--max-feedback-age", type=int, default=0, help="watchdog limit in periods (default: the file's)")
    ap.add_argument("--only", nargs="*", help="phases to run (default: all, then the report)")
    a = ap.parse_args()
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    phases = a.only or ["floor", "learn_encoders", "learn_mocap", "ff", "star_encoders", "star_mocap", "report"]
    results = {}
    try:
        for name in phases:
            if name == "report":
                report(a)
            elif name == "figure":
                figure(a)
            else:
                results[name] = run_phase(a, name, results)
    finally:
        stop_children()


if __name__ == "__main__":
    main()
