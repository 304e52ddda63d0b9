"""The control loop's thread makes no system call but its sleep, paced as `run --realtime` is.

`trispace run --robot sim --realtime` runs its loop on the process's main thread; strace follows
every thread (-f) and names each call's thread. Between the loop's first and last sleep
(clock_nanosleep with an absolute deadline) the main thread may make clock_nanosleep calls only:
no write to the terminal (the progress bar is another thread's), no read of /proc, no futex,
no allocation that reaches the kernel. The progress bar is on (not -q). Run by ctest with
TRISPACE_CLI and TRISPACE_SOURCE_DIR set.
"""
import os
import re
import shutil
import subprocess
import tempfile

import pytest

CLI = os.environ.get("TRISPACE_CLI", "build/apps/trispace/trispace")
SOURCE = os.environ.get("TRISPACE_SOURCE_DIR", ".")
STAR = os.path.join(SOURCE, "experiments", "bmarm_star_row3.yaml")
LINE = re.compile(r"^(\d+)\s+(?:<\.\.\. )?([a-z_0-9]+)[( ]")


def loop_thread_calls(trace_path):
    """The main thread's calls (the traced program's first thread, which execve'd) between its
    first and last absolute clock_nanosleep."""
    calls = []
    main_tid = None
    with open(trace_path) as trace:
        for line in trace:
            if main_tid is None and " execve(" in line:
                main_tid = int(line.split()[0])
            m = LINE.match(line)
            if m and int(m.group(1)) == main_tid and "resumed>" not in line:
                calls.append((m.group(2), line.strip()))
    sleeps = [i for i, (name, text) in enumerate(calls) if name == "clock_nanosleep" and "TIMER_ABSTIME" in text]
    assert len(sleeps) >= 50, f"the loop slept {len(sleeps)} times: was it paced?"
    return calls[sleeps[0]:sleeps[-1] + 1]


@pytest.mark.skipif(shutil.which("strace") is None, reason="strace is not installed (Debian: strace)")
def test_the_paced_loop_thread_only_sleeps():
    out = tempfile.mkdtemp(prefix="trispace_syscalls_")
    trace = os.path.join(out, "trace.txt")
    # Without SCHED_FIFO and mlockall (strace slows every call; a real-time thread under it could
    # starve the machine): the loop's own calls are the same either way.
    # LeakSanitizer cannot run under ptrace (the sanitized build): its leak check is off here, the
    # rest of the sanitizers stay on.
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
    proc = subprocess.Popen(["strace", "-f", "-qq", "-o", trace, CLI, "run", STAR, "--robot", "sim",
                             "--realtime", "--no-realtime-priority", "--duration", "1", "-o", out],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 0, stdout + stderr
    window = loop_thread_calls(trace)
    others = [text for name, text in window if name != "clock_nanosleep"]
    sleeps = len(window) - len(others)
    print(f"loop thread: {sleeps} clock_nanosleep calls and {len(others)} others in its loop")
    assert not others, "system calls on the loop's thread:\n" + "\n".join(others[:20])
