"""Through ROS, the control loop's thread makes no system call but its sleep and allocates nothing
(issue 24): `trispace run --robot ros --realtime` against the virtual robot, the progress bar on.

As tests/online/test_loop_syscalls.py on the simulated robot, with one difference: before the loop
the ROS robot's constructor sleeps to absolute deadlines too (waiting for the robot to subscribe),
with ROS calls between, so the window is the loop's periods (tests/support/loop_thread.py): from
its first period to its last under strace, from its tenth for the allocation count. send() only
writes a triple buffer that the publisher thread polls; a wake-up (a semaphore post, as before
2026-12-20) is a futex call on the loop's thread, which the strace test catches.
With TRISPACE_TRANSPORT=ros2 (ctest's ros2.loop_thread), the same through ROS 2 over DDS.
"""
import os
import shutil
import subprocess
import sys

import pytest

from ros_common import CLI, LIMIT, SOURCE, STAR, TRANSPORT, ros_env, start_virtual_robot, stop  # noqa: F401

sys.path.insert(0, os.path.join(SOURCE, "tests", "support"))
from loop_thread import (check_loop_allocates_nothing, check_loop_only_sleeps, preload_env,  # noqa: E402
                         strace_env, uses_address_sanitizer)

PERIOD = 0.01  # the star's control period (100 Hz)
RUN = ["run", STAR, "--robot", TRANSPORT, "--realtime", "--no-realtime-priority", "--duration", "1",
       "--max-feedback-age", LIMIT]


def run_against_the_virtual_robot(env, out, prefix=(), run_env=None):
    """One run, repeated (up to three) when it was safe-stopped: strace slows every thread it follows
    (through ROS 2 every DDS send and receive of the runner is traced), and this VM freezes a virtual
    CPU for up to 155 ms at times (ros_common). Either can stop the run for silence from the robot,
    or, delaying feedback and commands, for its tracking error (a CI run through ROS 2 under strace
    and AddressSanitizer: 0.144 m at 0.9 s against the bound of 0.1; untraced, the same first second
    peaks at 0.021 m). That is the machine's, not what this test is about (the system calls and
    allocations of the loop's thread); ros.online and ros2.online judge the tracking. A run that
    found no master, though the virtual robot had just registered with it, is repeated too: a CI run
    (2026-12-21) saw that once, in a test whose pytest timed 33 s what ctest timed at 11 s (the VM's
    clocks disagreed by 22 s; how that failed roscpp's master check was not found); never here, in
    7 runs, 3 of them with the CPU loaded."""
    outputs = []
    for attempt in range(3):
        robot, _ = start_virtual_robot(env)
        try:
            proc = subprocess.run([*prefix, CLI, *RUN, "-o", f"{out}{attempt}"], capture_output=True, text=True,
                                  env=run_env or env, timeout=300)
        finally:
            stop(robot)
        if proc.returncode == 0:
            return proc
        outputs.append(proc.stdout + proc.stderr)
        if "safe stop" not in proc.stderr and "no master" not in proc.stderr:
            break  # not stopped by the loop (an error before it, a crash): no retry
        print(f"\nattempt {attempt}: safe-stopped: {proc.stdout.strip()}\n{proc.stderr.strip()}")
    pytest.fail("the run failed:\n" + "\n".join(outputs))


@pytest.mark.skipif(shutil.which("strace") is None, reason="strace is not installed (Debian: strace)")
def test_the_loop_thread_only_sleeps_through_ros(ros_env, tmp_path):
    trace = str(tmp_path / "trace.txt")
    run_against_the_virtual_robot(strace_env(ros_env), str(tmp_path / "run"), ["strace", "-f", "-qq", "-o", trace])
    check_loop_only_sleeps(trace, PERIOD, "ROS")


@pytest.mark.skipif(uses_address_sanitizer(CLI), reason="the sanitized build's allocator is AddressSanitizer's")
def test_the_loop_thread_allocates_nothing_through_ros(ros_env, tmp_path):
    report = str(tmp_path / "allocations.txt")
    run_against_the_virtual_robot(ros_env, str(tmp_path / "run"), run_env=preload_env(ros_env, report))
    check_loop_allocates_nothing(report, PERIOD, "ROS")
