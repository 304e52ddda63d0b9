"""What the ROS tests share: a roscore of their own on a free loopback port, the virtual robot,
`trispace run --robot ros`, and the log reader. Run by ctest with TRISPACE_CLI and
TRISPACE_SOURCE_DIR set."""
import csv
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


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def ros_env():
    """A roscore of our own on loopback; yields the environment for its clients."""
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


def start_virtual_robot(env, *extra):
    stats = os.path.join(env["TRISPACE_TEST_HOME"], "virtual_robot.json")
    proc = subprocess.Popen([CLI, "virtual-robot", STAR, "--stats", stats, *extra], env=env,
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


def run_online(env, out, *extra, limit=LIMIT, **popen):
    return subprocess.Popen([CLI, "run", STAR, "--robot", "ros", "-o", out, "-q", "--max-feedback-age", limit,
                             *extra], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **popen)


def read_log(path):
    with open(path) as f:
        return list(csv.DictReader(f))


