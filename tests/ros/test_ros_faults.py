"""Faults injected through ROS 1 into `trispace run EXPERIMENT --robot ros --realtime` (issue 24), and
with TRISPACE_TRANSPORT=ros2 (ctest's ros2.faults) the same through ROS 2 over DDS (issue 27).

Each fault: a roscore of its own, the virtual robot (faults in its feedback or transport come from
`virtual-robot --fault KIND`, from 1 s after its first command; a robot killed or frozen, and the
master dying, from signals sent here), an observer node that records when the controller's latched
`safe_stop` arrives (CLOCK_MONOTONIC, as the signals' times), and the run.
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

The session case (the robot killed during the move back to the start between two trials) runs
`--trials 2` and checks the move's abandonment, the hold, exit code 4 and what trial 0 wrote. The
measured times are in docs/online.md, "Faults injected".
"""
import json
import os
import signal
import subprocess
import time

import pytest

from ros_common import (CLI, LIMIT, STAR, TRANSPORT, WIRE, read_log, ros_env, run_online,  # noqa: F401
                        run_until_the_fault_comes_first, start_virtual_robot, stop)

PERIOD = 0.01  # the experiment's control period (100 Hz)
FAULT_AFTER = 1.0  # s after the first command
FROZEN_TIME = 0.2  # online.frozen_sensor_time's default

OBSERVER = """
import time, rospy
from std_msgs.msg import Bool
rospy.init_node("fault_observer", anonymous=True, disable_signals=True)
def on_stop(m):
    print("safe_stop", int(m.data), time.monotonic(), flush=True)
rospy.Subscriber("/trispace/safe_stop", Bool, on_stop, queue_size=10)
print("ready", flush=True)
while True:
    time.sleep(1)
"""

RESULTS = {}


# It does not subscribe to the commands: `run` starts once someone does, and that must be the robot.
# Through ROS 2 (TRISPACE_TRANSPORT=ros2) it is the wire test's DDS program, reading the latched
# rt/trispace/safe_stop through its own IDL, with ROS 2's QoS for a latched topic.
def start_observer(env):
    command = [WIRE, "safe-stop", "rt/trispace/safe_stop"] if TRANSPORT == "ros2" else ["/usr/bin/python3", "-c", OBSERVER]
    proc = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    assert proc.stdout.readline().strip() == "ready"
    return proc


def observed(proc):
    """The monotonic time the first safe_stop true reached the observer, or None."""
    time.sleep(0.3)
    proc.kill()
    out, _ = proc.communicate()
    for line in out.splitlines():
        words = line.split()
        if words[0] == "safe_stop" and words[1] == "1":
            return float(words[2])
    return None


def fault_case(env, tmp_path, fault=None, inject=None, run_args=(), limit=LIMIT):
    """Runs the experiment against the virtual robot with `fault` (virtual-robot --fault) or
    `inject(robot)` (a signal sent here 2 s after the run is started, about 1 s into its
    trajectory; returns the monotonic time of the fault). Returns what the checks need."""
    extra = ["--fault", fault, "--fault-after", str(FAULT_AFTER)] if fault else []
    robot, stats_path = start_virtual_robot(env, *extra)
    observer = start_observer(env)
    fault_mono = None
    try:
        run = run_online(env, str(tmp_path / "ros"), "--realtime", *run_args, limit=limit)
        if inject:
            time.sleep(2.0)
            fault_mono = inject(robot)
        out, err = run.communicate(timeout=60)
    finally:
        if robot.poll() is None:
            os.kill(robot.pid, signal.SIGCONT)  # a frozen robot: let it hear the stop, then stop it
            time.sleep(0.5)
        stop(robot)
        stop_seen = observed(observer)
    stats = json.load(open(stats_path)) if os.path.exists(stats_path) else None
    summary = json.load(open(tmp_path / "ros" / "summary.json"))
    rows = read_log(tmp_path / "ros" / "log.csv")
    return run.returncode, out + err, summary, rows, stats, fault_mono, stop_seen


def check(name, result, reason, bound_periods, robot_alive=True, silence=False):
    """`silence`: from the fault on no sample is valid (the robot killed or frozen, or every sample
    rejected, as NaN's), so it began with the last valid sample (`periods_after_last_feedback`, on
    the runner's own clock, is the detection time)."""
    code, output, summary, rows, stats, fault_mono, stop_seen = result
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
    # The detection time on the runner's clock: from the virtual robot's fault (its time after its
    # first command, which is the run's period 0: the run starts only once the robot subscribes)
    # to the safe stop's trajectory time, which the periods the loop lost to a freeze do not
    # advance (loop.skipped_periods); for a robot gone silent, from its last valid sample. On the
    # wall clock: from a fault sent from here to the safe_stop reaching the observer.
    runner = None
    if silence:
        runner = stop_info["periods_after_last_feedback"]
    elif fault_mono is None and stats is not None and stats["fault_began_s"] > 0:
        runner = (stop_info["time"] - stats["fault_began_s"]) / PERIOD
    late = (summary["loop"]["jitter_max_us"] or 0.0) / (PERIOD * 1e6)
    wall = (stop_seen - fault_mono) / PERIOD if fault_mono is not None else None
    RESULTS[name] = (runner, wall, stop_info["periods_after_last_feedback"], late, stop_info["reason"])
    fmt = lambda v: "n/a" if v is None else f"{v:.1f}"
    print(f"\nFAULT {name}: detected after {fmt(runner)} periods (runner's clock), safe_stop at the robot's side"
          f" after {fmt(wall)} periods (wall clock); {fmt(stop_info['periods_after_last_feedback'])} periods after"
          f" the last valid sample; the loop's worst lateness {late:.1f} periods, skipped"
          f" {summary['loop'].get('skipped_periods')}; reason: {stop_info['reason']};"
          f" rejected {summary['feedback']['rejected']} (last: {summary['feedback']['last_rejection']})")
    measured = runner if runner is not None else wall
    if bound_periods is not None:
        assert measured is not None and measured <= bound_periods + late, (runner, wall, bound_periods, late)


limit = int(LIMIT)
no_valid = lambda r: r.startswith("no valid feedback for")
# No valid sample for the limit, seen on the runner's clock ("no valid feedback") or on the robot's
# (its newest valid stamp as old as the limit: "stamps lag"): two checks of one silence at one
# limit, and which fires first when a period falls at the limit is a tie (through ROS 2 both were
# seen, in the same fault, from one run to the next).
silent = lambda r: no_valid(r) or r.startswith("the robot's stamps lag")


def test_robot_killed(ros_env, tmp_path):
    def kill(robot):
        robot.kill()
        return time.monotonic()
    result = fault_case(ros_env, tmp_path, inject=kill)
    # Its subscription closes (NoReceiver, fast) or its feedback stops (the limit).
    check("robot killed (SIGKILL)", result, lambda r: silent(r) or "nobody takes the commands" in r,
          limit + 2, robot_alive=False, silence=True)


def test_robot_frozen(ros_env, tmp_path):
    def freeze(robot):
        os.kill(robot.pid, signal.SIGSTOP)
        return time.monotonic()
    result = fault_case(ros_env, tmp_path, inject=freeze)
    # Through ROS 2 the latched safe_stop lives in the runner's DDS writer, which is gone when the
    # runner exits, before the robot is thawed (ROS 1's TCP connection left it in the robot's socket
    # buffer): there the thawed robot brakes by its own watchdog, on the controller's silence, or on
    # the safe_stop sample when DDS had put it in the robot's socket buffer before the writer went
    # (a sanitized CI rehearsal, 2026-12-21: holds 1, command_timeouts 0: the hold on the safe
    # stop). Either is the hold reaching the robot, which `holds` counts.
    dds = TRANSPORT == "ros2"
    check("robot frozen (SIGSTOP)", result, silent, limit + 2, robot_alive=not dds, silence=True)
    summary, stats = result[2], result[4]
    # Not stopped early. periods_after_last_feedback counts from the last sample's arrival, while the
    # runner may stop on its stamp (the robot's stamps lag: stamp plus the quickest transport seen,
    # docs/online.md), which comes sooner by that sample's transport delay beyond the quickest: in
    # a sanitized CI run 250.4 ms by the stamp were 24.98 periods by the arrival. A period covers it.
    assert summary["safe_stop"]["periods_after_last_feedback"] > limit - 1
    if dds:
        assert stats is not None and stats["holds"] >= 1, stats
        print(f"the thawed robot held {stats['holds']} time(s), {stats['command_timeouts']} on the controller's silence")


@pytest.mark.parametrize("fault", ["stamps-frozen", "stamps-backwards", "nan", "missing-cable", "unknown-names",
                                   "jump"])
def test_rejected_feedback(ros_env, tmp_path, fault):
    result = fault_case(ros_env, tmp_path, fault=fault)
    check(fault, result, silent, limit + 2)
    summary = result[2]
    assert summary["feedback"]["rejected"] > limit, summary["feedback"]
    # Every sample after the fault fails the same check (the jump's, 5 cm a sample, may later pass
    # length_max as well, and the others have no verdict of their own: NaN).
    if fault.startswith("stamps-"):
        assert summary["feedback"]["last_rejection"] == "stamp not after the last sample's", summary["feedback"]


def test_nan_at_the_default_limit(ros_env, tmp_path):
    result = run_until_the_fault_comes_first(lambda a: fault_case(ros_env, tmp_path / str(a), fault="nan", limit="2"))
    # On the runner's clock alone: at a bound of 4 periods, a step between its clock and the robot's
    # would decide (tests/udp/test_udp_faults.py, check, says what a CI run measured that way).
    check("nan, default limit (2 periods)", result, silent, 2 + 2, silence=True)


def test_values_frozen_with_stamps_advancing(ros_env, tmp_path):
    result = fault_case(ros_env, tmp_path, fault="values-frozen")
    check("values frozen, stamps advancing", result, lambda r: "frozen" in r, FROZEN_TIME / PERIOD + 2)


def test_robot_clock_jumps(ros_env, tmp_path):
    # Seen either as samples rejected (their stamps advance 2 s more than their arrivals: no valid
    # feedback for the limit) or as stamps lagging the clock offset measured at the start; both
    # take the limit here (250 ms), whichever the loop sees first.
    result = fault_case(ros_env, tmp_path, fault="clock-jump")
    check("robot's clock jumps 2 s ahead", result, lambda r: "stamps" in r or no_valid(r), limit + 2)
    feedback = result[2]["feedback"]
    assert "stamps" in result[2]["safe_stop"]["reason"] or "clock" in (feedback["last_rejection"] or ""), feedback


def test_samples_queued_before_the_run(ros_env, tmp_path):
    # The robot sends 100 samples stamped a second old as the run connects, then nothing: they
    # are dropped at the run's start (none may pass for fresh), so the start-up timeout (5 s; the
    # experiment has no online section for --set to change) stops it.
    result = fault_case(ros_env, tmp_path, fault="queued")
    check("samples queued before the run", result, lambda r: r.startswith("no valid feedback"), None)
    summary = result[2]
    # All 100 were queued before the run began (the robot subscribed to the commands only after
    # sending them, and the run waits for that): none was seen, none was taken for fresh.
    assert summary["feedback"]["samples"] == 0 and summary["steps"] <= 1, (summary["feedback"], summary["steps"])


def test_nobody_subscribed_to_the_commands(ros_env, tmp_path):
    result = fault_case(ros_env, tmp_path, fault="no-subscriber")
    # The robot's unsubscription reaches the runner through the transport's teardown, the monitor's
    # 5 ms poll and the next period's send: about 2 periods measured here (1.9-2.0), 2.9 in the
    # sanitized build, whose threads run slower; 3 periods is the bound for both.
    check("nobody subscribed to the commands", result, lambda r: "nobody takes the commands" in r, 3)


@pytest.mark.skipif(TRANSPORT == "ros2", reason="DDS has no master: discovery is peer to peer (docs/ros2.md)")
def test_master_dies(ros_env, tmp_path):
    def kill_master(robot):
        # rosmaster, roscore's child in a session of its own (the fixture stops roscore and rosout).
        master = subprocess.check_output(["pgrep", "-P", ros_env["TRISPACE_ROSCORE_PID"], "rosmaster"], text=True)
        os.kill(int(master.split()[0]), signal.SIGKILL)
        return time.monotonic()
    result = fault_case(ros_env, tmp_path, inject=kill_master)
    # Checked every 20 ms, lost after two failed checks: up to 4 periods, plus 2 (on the wall
    # clock, to the observer: the runner cannot see when the master died).
    check("ROS master dies", result, lambda r: "disconnected" in r, 6)


def test_robot_dies_during_the_return_move_between_trials(ros_env, tmp_path):
    """A session of two trials (1 s of the star each, a 2 s move back to the start before each): the
    robot is killed 1 s into the move before trial 1. The move is abandoned with a hold, the session
    stops (exit 4) saying where and why, and what trial 0 wrote is whole."""
    robot, _ = start_virtual_robot(ros_env)
    observer = start_observer(ros_env)
    out = tmp_path / "session"
    try:
        run = subprocess.Popen([CLI, "run", STAR, "--robot", TRANSPORT, "--realtime", "--trials", "2", "--duration", "1",
                                "--return-time", "2", "--max-feedback-age", LIMIT, "-o", str(out)],
                               env=ros_env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        printed = []
        for line in run.stdout:  # the session prints each trial as it ends
            printed.append(line)
            if "trial 0 (iteration" in line:
                break
        assert any("trial 0 (iteration" in line for line in printed), "".join(printed) + run.stderr.read()
        time.sleep(1.0)  # the return move before trial 1 is half done (its settle follows)
        fault_mono = time.monotonic()  # before the signal: the time measured bounds the detection's
        robot.kill()
        rest, err = run.communicate(timeout=60)
    finally:
        stop(robot)
        stop_seen = observed(observer)
    output = "".join(printed) + rest + err
    assert run.returncode == 4, output
    assert "the move back to the start before trial 1 was abandoned" in err, err
    nobody = "nobody takes the commands" in err
    quiet = "no valid feedback for" in err or "the robot's stamps lag" in err
    assert nobody or quiet, err
    assert stop_seen is not None, "no safe_stop reached the observer"
    wall = (stop_seen - fault_mono) / PERIOD
    # A killed robot's subscription closes at once (the monitor polls every 5 ms); silence takes the
    # limit. Plus the longest freeze of this VM (155 ms, 16 periods), which may fall on either side.
    bound = (2 if nobody else limit + 2) + 16
    RESULTS["robot killed during the return move"] = (None, wall, None, 0.0, err.strip().splitlines()[-1].split(": ", 2)[-1])
    print(f"\nFAULT robot killed during the return move: safe_stop at the robot's side after {wall:.1f} periods"
          f" (wall clock); {err.strip()}")
    assert wall <= bound, (wall, bound)
    learn = json.load(open(out / "learn.json"))
    assert "the move back to the start before trial 1" in learn["interrupted"], learn
    with open(out / "trials.csv") as f:
        assert len(f.read().strip().splitlines()) == 2  # the header and trial 0
    rows = read_log(out / "trial_000" / "log.csv")
    assert len(rows) == 100 and all(None not in r.values() for r in rows)


def test_zz_table():
    """Prints the detection times measured above (runs last: pytest keeps the file's order)."""
    print("\nfault | runner periods | wall periods | after last valid | loop lateness | reason")
    for name, (runner, wall, after, late, reason) in RESULTS.items():
        fmt = lambda v: "n/a" if v is None else f"{v:.1f}"
        print(f"{name} | {fmt(runner)} | {fmt(wall)} | {fmt(after)} | {late:.1f} | {reason}")
