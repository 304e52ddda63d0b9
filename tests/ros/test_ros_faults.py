"""Faults injected through ROS 1 into `trispace run EXPERIMENT --robot ros --realtime` (issue 24).

Each fault: a roscore of its own, the virtual robot (faults in its feedback or transport come from
`virtual-robot --fault KIND`, from 1 s after its first command; a robot killed or frozen, and the
master dying, from signals sent here), an observer node that records when the controller's first
command and its latched `safe_stop` arrive (CLOCK_MONOTONIC, as the other processes), and the run.
For each: exit code 4, a safe stop with the expected reason, the log whole (one row per step), the
hold sent (`safe_stop` true reached the observer, and the virtual robot braked when it was alive to
hear it), and the detection time printed: the safe stop's time minus the fault's, in control
periods, on the runner's clock and on the wall clock (the observer's).

Bounds. The watchdog's limit here is LIMIT (25 periods) for the reason given in ros_common: this
VM freezes a virtual CPU for 100-155 ms about every 1.5 s. A fault detected by the limit (no valid
sample) is allowed the limit plus 2 periods plus the loop's own worst wake-up lateness of that run
(`loop.jitter_max_us`, the freeze the loop itself suffered); the other faults 2 periods (frozen
values: `online.frozen_sensor_time`, 0.2 s, plus 2) plus the same lateness. The lateness term is the
VM's, not ours: it is printed with each result.

Until the core's watchdog checks stamps, sequence numbers, jumps, frozen sensors and the stamps'
lag (the lead's branch), stamps-frozen, stamps-backwards, jump, values-frozen and clock-jump fail
here: the run goes on with that feedback, or stops later for another reason.
"""
import json
import os
import signal
import subprocess
import time

import pytest

from ros_common import CLI, LIMIT, read_log, ros_env, run_online, start_virtual_robot, stop  # noqa: F401

PERIOD = 0.01  # the experiment's control period (100 Hz)
FAULT_AFTER = 1.0  # s after the first command
FROZEN_TIME = 0.2  # online.frozen_sensor_time's default

OBSERVER = """
import sys, time, rospy
from std_msgs.msg import Bool
from sensor_msgs.msg import JointState
rospy.init_node("fault_observer", anonymous=True, disable_signals=True)
first = []
def on_command(m):
    if not first:
        first.append(time.monotonic())
        print("command", first[0], flush=True)
def on_stop(m):
    print("safe_stop", int(m.data), time.monotonic(), flush=True)
if sys.argv[1] == "1":
    rospy.Subscriber("/trispace/cable_commands", JointState, on_command, queue_size=1)
rospy.Subscriber("/trispace/safe_stop", Bool, on_stop, queue_size=10)
print("ready", flush=True)
while True:
    time.sleep(1)
"""

RESULTS = {}


def start_observer(env, commands=True):
    proc = subprocess.Popen(["/usr/bin/python3", "-c", OBSERVER, "1" if commands else "0"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    assert proc.stdout.readline().strip() == "ready"
    return proc


def observed(proc):
    """(first command's monotonic time or None, monotonic time of the first safe_stop true or None)."""
    time.sleep(0.3)
    proc.kill()
    out, _ = proc.communicate()
    first = stop_at = None
    for line in out.splitlines():
        words = line.split()
        if words[0] == "command":
            first = float(words[1])
        elif words[0] == "safe_stop" and words[1] == "1" and stop_at is None:
            stop_at = float(words[2])
    return first, stop_at


def fault_case(env, tmp_path, fault=None, inject=None, run_args=(), observe_commands=True):
    """Runs the experiment against the virtual robot with `fault` (virtual-robot --fault) or
    `inject(robot)` (a signal sent here after FAULT_AFTER s of run; returns the monotonic time of
    the fault). Returns what the checks need."""
    extra = ["--fault", fault, "--fault-after", str(FAULT_AFTER)] if fault else []
    robot, stats_path = start_virtual_robot(env, *extra)
    observer = start_observer(env, observe_commands)
    fault_mono = None
    try:
        run = run_online(env, str(tmp_path / "ros"), "--realtime", *run_args)
        if inject:
            # FAULT_AFTER s after the run's first command (the observer prints it).
            line = observer.stdout.readline().split()
            while line and line[0] != "command":  # the latched safe_stop false comes first
                line = observer.stdout.readline().split()
            assert line, "the observer saw no command"
            time.sleep(max(0.0, float(line[1]) + FAULT_AFTER - time.monotonic()))
            fault_mono = inject(robot)
        out, err = run.communicate(timeout=60)
    finally:
        if robot.poll() is None:
            os.kill(robot.pid, signal.SIGCONT)  # a frozen robot: let it hear the stop, then stop it
            time.sleep(0.5)
        stop(robot)
        first_command, stop_seen = observed(observer)
    if inject and first_command is None:
        first_command = float(line[1])
    stats = json.load(open(stats_path)) if os.path.exists(stats_path) else None
    summary = json.load(open(tmp_path / "ros" / "summary.json"))
    rows = read_log(tmp_path / "ros" / "log.csv")
    return run.returncode, out + err, summary, rows, stats, fault_mono, first_command, stop_seen


def check(name, result, reason, bound_periods, robot_alive=True):
    code, output, summary, rows, stats, fault_mono, first_command, stop_seen = result
    stop_info = summary["safe_stop"]
    assert code == 4, output
    assert stop_info["triggered"], stop_info
    assert reason(stop_info["reason"]), stop_info
    assert len(rows) == summary["steps"], (len(rows), summary["steps"])
    assert all(None not in r.values() for r in rows)
    assert abs(float(rows[-1]["t"]) - stop_info["time"]) <= 0.011 if rows else True
    # The hold reached the robot's side: the latched safe_stop, and the virtual robot braked.
    assert stop_seen is not None, "no safe_stop reached the observer"
    if robot_alive:
        assert stats is not None and stats["safe_stops"] >= 1 and stats["holds"] >= 1, stats
    # When the fault began: on the runner's clock (trajectory time, which the periods the loop lost
    # to a freeze do not advance: loop.skipped_periods) and on the wall clock.
    if fault_mono is None and stats is not None and stats["fault_began_s"] >= 0:
        fault_t = stats["fault_began_s"]
        fault_mono = first_command + fault_t if first_command is not None else None
    else:
        fault_t = fault_mono - first_command if fault_mono is not None else None
    late = (summary["loop"]["jitter_max_us"] or 0.0) / (PERIOD * 1e6)
    runner = (stop_info["time"] - fault_t) / PERIOD if fault_t is not None else None
    wall = (stop_seen - fault_mono) / PERIOD if fault_mono is not None else None
    RESULTS[name] = (runner, wall, stop_info["periods_after_last_feedback"], late, stop_info["reason"])
    fmt = lambda v: "n/a" if v is None else f"{v:.1f}"
    print(f"\nFAULT {name}: detected after {fmt(runner)} periods (runner's clock), safe_stop at the robot's side"
          f" after {fmt(wall)} periods (wall clock); {fmt(stop_info['periods_after_last_feedback'])} periods after"
          f" the last valid sample; the loop's worst lateness {late:.1f} periods, skipped"
          f" {summary['loop'].get('skipped_periods')}; reason: {stop_info['reason']};"
          f" rejected {summary['feedback']['rejected']} (last: {summary['feedback']['last_rejection']})")
    if bound_periods is not None and runner is not None:
        assert runner <= bound_periods + late, (runner, bound_periods, late)


limit = int(LIMIT)
no_valid = lambda r: r.startswith("no valid feedback for")


def test_robot_killed(ros_env, tmp_path):
    def kill(robot):
        robot.kill()
        return time.monotonic()
    result = fault_case(ros_env, tmp_path, inject=kill)
    # Its subscription closes (NoReceiver, fast) or its feedback stops (the limit).
    check("robot killed (SIGKILL)", result, lambda r: no_valid(r) or "nobody takes the commands" in r,
          limit + 2, robot_alive=False)


def test_robot_frozen(ros_env, tmp_path):
    def freeze(robot):
        os.kill(robot.pid, signal.SIGSTOP)
        return time.monotonic()
    result = fault_case(ros_env, tmp_path, inject=freeze)
    check("robot frozen (SIGSTOP)", result, no_valid, limit + 2)
    summary = result[2]
    assert summary["safe_stop"]["periods_after_last_feedback"] > limit


@pytest.mark.parametrize("fault", ["stamps-frozen", "stamps-backwards", "nan", "missing-cable", "unknown-names",
                                   "jump"])
def test_rejected_feedback(ros_env, tmp_path, fault):
    result = fault_case(ros_env, tmp_path, fault=fault)
    check(fault, result, no_valid, limit + 2)
    summary = result[2]
    assert summary["feedback"]["rejected"] > limit, summary["feedback"]
    # Every sample after the fault fails the same check (the jump's, 5 cm a sample, may later pass
    # length_max as well, and the others have no verdict of their own: NaN).
    if fault.startswith("stamps-"):
        assert summary["feedback"]["last_rejection"] == "stamp not after the last sample's", summary["feedback"]


def test_values_frozen_with_stamps_advancing(ros_env, tmp_path):
    result = fault_case(ros_env, tmp_path, fault="values-frozen")
    check("values frozen, stamps advancing", result, lambda r: "frozen" in r, FROZEN_TIME / PERIOD + 2)


def test_robot_clock_jumps(ros_env, tmp_path):
    result = fault_case(ros_env, tmp_path, fault="clock-jump")
    check("robot's clock jumps 2 s ahead", result, lambda r: "stamps" in r, limit + 2)


def test_samples_queued_before_the_run(ros_env, tmp_path):
    # The robot sends 100 samples stamped a second old as the run connects, then nothing: they
    # are dropped at the run's start (none may pass for fresh), so the start-up timeout (5 s; the
    # experiment has no online section for --set to change) stops it.
    # (No observer of the commands: the run waits for the robot's subscription, not the observer's.)
    result = fault_case(ros_env, tmp_path, fault="queued", observe_commands=False)
    check("samples queued before the run", result, lambda r: r.startswith("no valid feedback"), None)
    summary = result[2]
    # All 100 were queued before the run began (the robot subscribed to the commands only after
    # sending them, and the run waits for that): none was seen, none was taken for fresh.
    assert summary["feedback"]["samples"] == 0 and summary["steps"] <= 1, (summary["feedback"], summary["steps"])


def test_nobody_subscribed_to_the_commands(ros_env, tmp_path):
    result = fault_case(ros_env, tmp_path, fault="no-subscriber", observe_commands=False)
    check("nobody subscribed to the commands", result, lambda r: "nobody takes the commands" in r, 2)


def test_master_dies(ros_env, tmp_path):
    def kill_master(robot):
        # rosmaster, roscore's child in a session of its own (the fixture stops roscore and rosout).
        master = subprocess.check_output(["pgrep", "-P", ros_env["TRISPACE_ROSCORE_PID"], "rosmaster"], text=True)
        os.kill(int(master.split()[0]), signal.SIGKILL)
        return time.monotonic()
    result = fault_case(ros_env, tmp_path, inject=kill_master)
    # Checked every 20 ms, lost after two failed checks: up to 4 periods, plus 2.
    check("ROS master dies", result, lambda r: "disconnected" in r, 6)


def test_zz_table():
    """Prints the detection times measured above (runs last: pytest keeps the file's order)."""
    print("\nfault | runner periods | wall periods | after last valid | loop lateness | reason")
    for name, (runner, wall, after, late, reason) in RESULTS.items():
        fmt = lambda v: "n/a" if v is None else f"{v:.1f}"
        print(f"{name} | {fmt(runner)} | {fmt(wall)} | {fmt(after)} | {late:.1f} | {reason}")
