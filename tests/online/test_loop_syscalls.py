"""The control loop's thread makes no system call but its sleep and allocates nothing, paced as
`run --realtime` is, with the progress bar on (another thread's).

`trispace run --robot sim --realtime` runs its loop on the process's main thread. Under strace
(-f, every thread named) the main thread may make clock_nanosleep calls only between its first and
last absolute sleep (clock_nanosleep with TIMER_ABSTIME): no write to the terminal, no read of
/proc, no futex, no allocation that reaches the kernel. With the allocation counter preloaded
(tests/support/loop_alloc_preload.cpp) the main thread's malloc count does not move from the
loop's tenth period to its last. Through ROS: tests/ros/test_ros_loop_thread.py. Run by ctest with
TRISPACE_CLI, TRISPACE_SOURCE_DIR and TRISPACE_ALLOC_PRELOAD set.
"""
import os
import shutil
import subprocess
import sys
import tempfile

import pytest

SOURCE = os.environ.get("TRISPACE_SOURCE_DIR", ".")
sys.path.insert(0, os.path.join(SOURCE, "tests", "support"))
from loop_thread import (loop_allocations, main_thread_calls, preload_env, read_alloc_report,  # noqa: E402
                         uses_address_sanitizer)

CLI = os.environ.get("TRISPACE_CLI", "build/apps/trispace/trispace")
STAR = os.path.join(SOURCE, "experiments", "bmarm_star_row3.yaml")
PERIOD = 0.01  # the star's control period (100 Hz)
# Without SCHED_FIFO and mlockall (strace slows every call; a real-time thread under it could
# starve the machine): the loop's own calls are the same either way.
RUN = ["run", STAR, "--robot", "sim", "--realtime", "--no-realtime-priority", "--duration", "1"]


@pytest.mark.skipif(shutil.which("strace") is None, reason="strace is not installed (Debian: strace)")
def test_the_paced_loop_thread_only_sleeps():
    out = tempfile.mkdtemp(prefix="trispace_syscalls_")
    trace = os.path.join(out, "trace.txt")
    # LeakSanitizer cannot run under ptrace (the sanitized build): its leak check is off here, the
    # rest of the sanitizers stay on.
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
    proc = subprocess.run(["strace", "-f", "-qq", "-o", trace, CLI, *RUN, "-o", out],
                          capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    calls = main_thread_calls(trace)
    sleeps = [i for i, (_, _, deadline) in enumerate(calls) if deadline is not None]
    assert len(sleeps) >= 50, f"the loop slept {len(sleeps)} times: was it paced?"
    window = calls[sleeps[0]:sleeps[-1] + 1]  # start-up's wait for the first sample included
    others = [text for name, text, _ in window if name != "clock_nanosleep"]
    print(f"loop thread: {len(window) - len(others)} clock_nanosleep calls and {len(others)} others in its loop")
    assert not others, "system calls on the loop's thread:\n" + "\n".join(others[:20])


@pytest.mark.skipif(uses_address_sanitizer(CLI), reason="the sanitized build's allocator is AddressSanitizer's")
def test_the_paced_loop_thread_allocates_nothing():
    out = tempfile.mkdtemp(prefix="trispace_allocs_")
    report = os.path.join(out, "allocations.txt")
    proc = subprocess.run([CLI, *RUN, "-o", out], capture_output=True, text=True, timeout=300,
                          env=preload_env(os.environ, report))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    sleeps = read_alloc_report(report)
    allocations, periods = loop_allocations(sleeps, PERIOD)
    print(f"loop thread: {allocations} allocations in {periods} periods (of {len(sleeps)} absolute sleeps)")
    assert periods >= 80, f"only {periods} periods found among {len(sleeps)} sleeps"
    assert sleeps[0][1] > 1000, "the counter saw almost no allocation before the loop (the model was loaded): not loaded?"
    assert allocations == 0
