"""What the ROS tests share: a roscore of their own on a free loopback port, the virtual robot,
`trispace run --robot ros`, and the log reader. Run by ctest with TRISPACE_CLI and
TRISPACE_SOURCE_DIR set.

With TRISPACE_TRANSPORT=ros2 the same helpers speak ROS 2 over DDS (docs/ros2.md) instead: the
`ros_env` fixture then gives a DDS domain of its own on loopback (a free ROS_DOMAIN_ID, Cyclone
DDS held to 127.0.0.1), the virtual robot runs with `--transport ros2` and `run` with
`--robot ros2`, and the observer of the latched safe stop is the wire test's own DDS program
(TRISPACE_ROS2_WIRE, built from an IDL of its own). tests/ros2 and ctest's ros2.faults use this."""
import csv
import json
import os
import signal
import socket
import subprocess
import tempfile
import time

import pytest

CLI = os.environ.get("TRISPACE_CLI", "build/apps/trispace/trispace")
SOURCE = os.environ.get("TRISPACE_SOURCE_DIR", ".")
STAR = os.path.join(SOURCE, "experiments", "bmarm_star_row3.yaml")
# The watchdog limit of these tests, in control periods. The default (2, 20 ms at 100 Hz) is
# right for a robot, but the virtual machines these tests run on freeze a virtual CPU for 100 to
# 155 ms about every 1.5 s, even for a busy-spinning process (measured 2026-12-15; docs/online.md,
# "Measured"): the virtual robot on a frozen CPU is then silent for that long. The tests whose
# subject is not the watchdog's default use 25 periods (250 ms), above the longest freeze seen.
LIMIT = "25"

TRANSPORT = os.environ.get("TRISPACE_TRANSPORT", "ros")  # ros (ROS 1) or ros2 (DDS)
WIRE = os.environ.get("TRISPACE_ROS2_WIRE", "")
# Cyclone DDS on loopback only: no multicast there, so the peers are found by unicast on it.
CYCLONEDDS_LOOPBACK = ("<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
                       "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
                       "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>"
                       "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def dds_env():
    """A DDS domain of our own on loopback (ROS 2): a ROS_DOMAIN_ID no other test here uses at the
    same time (from the process id), Cyclone DDS held to 127.0.0.1."""
    home = tempfile.mkdtemp(prefix="trispace_ros2_")
    env = dict(os.environ, ROS_DOMAIN_ID=str(1 + os.getpid() % 100), CYCLONEDDS_URI=CYCLONEDDS_LOOPBACK,
               TRISPACE_TEST_HOME=home)
    return env


@pytest.fixture
def ros_env():
    """A roscore of our own on loopback; yields the environment for its clients. For ROS 2, a DDS
    domain of our own instead (dds_env)."""
    if TRANSPORT == "ros2":
        yield dds_env()
        return
    port = free_port()
    home = tempfile.mkdtemp(prefix="trispace_ros_")
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1",
               ROS_HOSTNAME="127.0.0.1", ROS_HOME=home, ROS_LOG_DIR=os.path.join(home, "log"))
    core = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 30
    while time.time() < deadline:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                break
        time.sleep(0.1)
    else:
        os.killpg(core.pid, signal.SIGKILL)
        pytest.fail("roscore did not start")
    env["TRISPACE_TEST_HOME"] = home
    env["TRISPACE_ROSCORE_PID"] = str(core.pid)
    yield env
    try:
        os.killpg(core.pid, signal.SIGTERM)
        core.wait(10)
    except ProcessLookupError:  # the test killed it (the master dying mid-run)
        pass
    except subprocess.TimeoutExpired:
        os.killpg(core.pid, signal.SIGKILL)


def start_virtual_robot(env, *extra, experiment=STAR):
    stats = os.path.join(env["TRISPACE_TEST_HOME"], "virtual_robot.json")
    transport = ["--transport", TRANSPORT] if TRANSPORT != "ros" else []
    proc = subprocess.Popen([CLI, "virtual-robot", experiment, *transport, "--stats", stats, *extra], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    # Ready when it has said so (its publishers are then advertised).
    line = proc.stdout.readline()
    assert "virtual-robot" in line, line
    time.sleep(0.5)
    return proc, stats


def stop(proc, sig=signal.SIGINT):
    if proc.poll() is None:
        proc.send_signal(sig)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def run_star(env, out_dir):
    """One online run of the star against a virtual robot started for it, both stopped after:
    checks the run's exit, success, transport and error source, and returns (summary, the robot's
    stats path)."""
    robot, stats = start_virtual_robot(env)
    try:
        run = run_online(env, str(out_dir))
        out, err = run.communicate(timeout=120)
    finally:
        stop(robot)
    assert run.returncode == 0, out + err
    summary = json.load(open(os.path.join(str(out_dir), "summary.json")))
    assert summary["success"] and summary["robot"] == TRANSPORT, summary
    assert summary["error_from"] == "feedback"
    return summary, stats


def run_online(env, out, *extra, limit=LIMIT, experiment=STAR, **popen):
    return subprocess.Popen([CLI, "run", experiment, "--robot", TRANSPORT, "-o", out, "-q", "--max-feedback-age", limit,
                             *extra], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **popen)


def read_log(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def run_until_the_fault_comes_first(run_case):
    """The watchdog's default limit, 2 periods, as on hardware: a freeze of this VM longer than that
    before the fault stops the run too early (before the fault's time), and that run says nothing of
    the fault; it is repeated, up to three times. run_case(attempt) returns fault_case's result for
    a fault whose samples the runner rejects (NaN): a run stopped before the fault rejected none.
    That is the runner's own count, not a comparison of its clock with the robot's (the run's time
    against the robot's time after its first command), which a CI run found 1.24 s apart.
    Shared by the ROS, ROS 2 and UDP fault suites."""
    for attempt in range(3):
        result = run_case(attempt)
        summary = result[2]
        if summary["feedback"]["rejected"] > 0:
            return result
        print(f"\nattempt {attempt}: stopped by the VM before the fault: {summary['safe_stop']}")
    pytest.fail("the VM froze the robot before the fault in three runs")
