"""The virtual robot's faults (`virtual-robot --transport udp --fault KIND`, from 1 s after its
first command), and the robot killed or frozen, through UDP into `trispace run --robot udp`: each
ends in the safe stop docs/online.md's fault table gives, within its bound, the log whole, and the
hold taken by the robot when it was alive to take it (its --stats: safe_stops, holds). The bounds
are those of tests/ros/test_ros_faults.py: the watchdog's limit (LIMIT, 25 periods, for this VM's
freezes) plus 2 periods plus the loop's own worst lateness of the run; frozen values 20 + 2."""
import json
import os
import signal
import time

import pytest

from udp_common import (LIMIT, PERIOD, free_udp_port, results, run_online, run_until_the_fault_comes_first,
                        start_virtual_robot, stop)

FAULT_AFTER = 1.0
RESULTS = {}


def fault_case(tmp_path, fault=None, inject=None, limit=LIMIT):
    port = free_udp_port()
    extra = ["--fault", fault, "--fault-after", str(FAULT_AFTER)] if fault else []
    robot, stats_path = start_virtual_robot(tmp_path, port, *extra)
    try:
        run = run_online(tmp_path / "run", port, "--duration", "4", limit=limit)
        if inject:
            time.sleep(2.0)
            inject(robot)
        out, err = run.communicate(timeout=60)
    finally:
        if robot.poll() is None:
            os.kill(robot.pid, signal.SIGCONT)  # a frozen robot: let it hear the stop, then stop it
            time.sleep(0.5)
        stop(robot)
    summary, rows = results(tmp_path / "run")
    stats = json.load(open(stats_path)) if os.path.exists(stats_path) else None
    return run.returncode, out + err, summary, rows, stats


def check(name, result, reason, bound, robot_alive=True, silence=False):
    """`silence`: from the fault on no sample is valid (the robot killed or frozen, or every sample
    rejected), so the fault began with the last valid sample, and `periods_after_last_feedback`,
    on the runner's own clock, is the detection time. Otherwise it is taken from the robot's fault
    time after its first command, taken as the run's period 0, which holds only as far as the first
    command's trip: so the faults whose samples are all rejected are measured the first way. A CI
    run (2026-12-21) measured 126 periods the second way for a NaN fault at the 2-period limit,
    where every local run measures 2-3 both ways (the first way was not printed then, so which
    clock was 1.24 s off is not known; in the same run another test's pytest timed 33 s what
    ctest timed at 11 s)."""
    code, output, summary, rows, stats = result
    stop_info = summary["safe_stop"]
    assert code == 4, output
    assert stop_info["triggered"] and reason(stop_info["reason"]), stop_info
    assert len(rows) == summary["steps"], (len(rows), summary["steps"])
    if robot_alive:
        assert stats is not None and stats["safe_stops"] >= 1 and stats["holds"] >= 1, stats
    after_fault = (stop_info["time"] - stats["fault_began_s"]) / PERIOD if stats and stats["fault_began_s"] > 0 else None
    detected = stop_info["periods_after_last_feedback"] if silence else after_fault
    late = (summary["loop"]["jitter_max_us"] or 0.0) / (PERIOD * 1e6)
    RESULTS[name] = (detected, late, stop_info["reason"])
    fmt = lambda v: "n/a" if v is None else f"{v:.1f}"
    print(f"\nFAULT udp {name}: detected after {fmt(detected)} periods ({fmt(after_fault)} after the robot's fault"
          f" time, {fmt(stop_info['periods_after_last_feedback'])} after the last valid sample); the loop's worst"
          f" lateness {late:.1f};"
          f" reason: {stop_info['reason']}; rejected {summary['feedback']['rejected']}; udp {summary['udp']}")
    if bound is not None:
        assert detected <= bound + late, (detected, bound, late)


limit = int(LIMIT)
no_valid = lambda r: r.startswith("no valid feedback for")
# No valid sample for the limit, seen on the runner's clock ("no valid feedback") or on the robot's
# (its newest valid stamp as old as the limit: "stamps lag"): two checks of one silence at one
# limit, and which fires first when a period falls at the limit is a tie (a CI run saw the refused
# missing-cable samples end in the second; tests/ros/test_ros_faults.py accepts both likewise).
silent = lambda r: no_valid(r) or r.startswith("the robot's stamps lag")


def test_robot_killed(tmp_path):
    result = fault_case(tmp_path, inject=lambda robot: robot.kill())
    check("robot killed (SIGKILL)", result, silent, limit + 2, robot_alive=False, silence=True)


def test_robot_frozen(tmp_path):
    result = fault_case(tmp_path, inject=lambda robot: os.kill(robot.pid, signal.SIGSTOP))
    # Thawed after the run, it takes the safe stop from the runner's last heartbeats... which ended
    # with the run: so only the runner's side is checked.
    check("robot frozen (SIGSTOP)", result, silent, limit + 2, robot_alive=False, silence=True)


@pytest.mark.parametrize("fault", ["stamps-frozen", "stamps-backwards", "nan", "jump"])
def test_rejected_feedback(tmp_path, fault):
    result = fault_case(tmp_path, fault=fault)
    check(fault, result, silent, limit + 2, silence=True)
    assert result[2]["feedback"]["rejected"] > limit, result[2]["feedback"]


@pytest.mark.parametrize("fault", ["missing-cable", "unknown-names"])
def test_another_robots_samples_are_refused(tmp_path, fault):
    # On this wire a cable short is a sample of other sizes, and unknown names another model's id:
    # the adapter refuses them before the watchdog sees them.
    result = fault_case(tmp_path, fault=fault)
    check(fault, result, silent, limit + 2)
    summary = result[2]
    assert summary["udp"]["wrong_model"] > limit and summary["feedback"]["rejected"] == 0, summary["udp"]
    assert "refused" in result[1], result[1]


def test_nan_at_the_default_limit(tmp_path):
    result = run_until_the_fault_comes_first(lambda a: fault_case(tmp_path / str(a), fault="nan", limit="2"))
    check("nan, default limit (2 periods)", result, silent, 2 + 2, silence=True)


def test_values_frozen_with_stamps_advancing(tmp_path):
    check("values frozen, stamps advancing", fault_case(tmp_path, fault="values-frozen"), lambda r: "frozen" in r,
          0.2 / PERIOD + 2)


def test_robot_clock_jumps(tmp_path):
    result = fault_case(tmp_path, fault="clock-jump")
    check("robot's clock jumps 2 s ahead", result, lambda r: "stamps" in r or no_valid(r), limit + 2)


def test_robot_stops_taking_commands(tmp_path):
    # Its heartbeat (every 20 ms) drops ACCEPTING: `send` says nobody takes the commands.
    result = fault_case(tmp_path, fault="no-subscriber")
    check("robot stops taking commands", result, lambda r: "nobody takes the commands" in r, 3)


def test_samples_queued_before_the_run(tmp_path):
    result = fault_case(tmp_path, fault="queued")
    check("samples queued before the run", result, lambda r: r.startswith("no valid feedback"), None,
          robot_alive=False, silence=True)
    summary = result[2]
    assert summary["feedback"]["samples"] == 0 and summary["steps"] <= 1, (summary["feedback"], summary["steps"])


def test_zz_table():
    print("\nfault | detected (periods) | loop lateness | reason")
    for name, (detected, late, reason) in RESULTS.items():
        print(f"{name} | {'n/a' if detected is None else f'{detected:.1f}'} | {late:.1f} | {reason}")
