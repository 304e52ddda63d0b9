"""What the loop-thread tests share (tests/online/test_loop_syscalls.py, tests/ros/test_ros_loop_thread.py):
the main thread's calls from an strace of `trispace run --realtime`, the allocation report of the
preloaded counter (tests/support/loop_alloc_preload.cpp), and the loop's periods among the sleeps.

The control loop sleeps to absolute deadlines a whole number of periods apart (a period woken late
skips whole periods); the other absolute sleeps of the main thread (waiting for the first sample,
for a subscriber) are 1 or 10 ms after whenever they start. The loop's periods are the longest run
of consecutive absolute sleeps whose deadlines are so spaced."""
import os
import re
import subprocess

LINE = re.compile(r"^(\d+)\s+(?:<\.\.\. )?([a-z_0-9]+)[( ]")
DEADLINE = re.compile(r"TIMER_ABSTIME, \{tv_sec=(\d+), tv_nsec=(\d+)\}")


def uses_address_sanitizer(cli):
    """The preloaded counter cannot stand in for the allocator of a sanitized build."""
    out = subprocess.run(["ldd", cli], capture_output=True, text=True).stdout
    return "libasan" in out


def main_thread_calls(trace_path):
    """(name, text, deadline_ns or None) of each call of the traced program's first thread."""
    calls, main_tid = [], None
    with open(trace_path) as trace:
        for line in trace:
            if main_tid is None and " execve(" in line:
                main_tid = int(line.split()[0])
            m = LINE.match(line)
            if m and int(m.group(1)) == main_tid and "resumed>" not in line:
                d = DEADLINE.search(line) if m.group(2) == "clock_nanosleep" else None
                calls.append((m.group(2), line.strip(), int(d.group(1)) * 10**9 + int(d.group(2)) if d else None))
    return calls


def loop_periods(deadlines_ns, period_s, tolerance_ns=2000):
    """(first, last) indices into deadlines_ns of the longest run of deadlines a whole number of
    periods apart: the control loop's sleeps."""
    period = period_s * 1e9
    best, start = (0, 0), 0
    for i in range(1, len(deadlines_ns) + 1):
        if i < len(deadlines_ns):
            gap = deadlines_ns[i] - deadlines_ns[i - 1]
            periods = round(gap / period)
            if periods >= 1 and abs(gap - periods * period) <= tolerance_ns:
                continue
        if i - 1 - start > best[1] - best[0]:
            best = (start, i - 1)
        start = i
    return best


def loop_calls(calls, period_s):
    """The main thread's calls from the loop's first period sleep to its last, and the number of
    period sleeps."""
    sleeps = [i for i, (_, _, d) in enumerate(calls) if d is not None]
    first, last = loop_periods([calls[i][2] for i in sleeps], period_s)
    return calls[sleeps[first]:sleeps[last] + 1], last - first + 1


def read_alloc_report(path):
    """[(deadline_ns, allocations so far)] per absolute sleep of the main thread."""
    with open(path) as f:
        return [tuple(int(v) for v in line.split()) for line in f if line.strip()]


def loop_allocations(report, period_s, skip=10):
    """Allocations of the main thread from the loop's `skip`-th period to its last, and the
    number of periods counted."""
    first, last = loop_periods([d for d, _ in report], period_s)
    first = min(first + skip, last)
    return report[last][1] - report[first][1], last - first


def preload_env(env, report):
    env = dict(env)
    env["LD_PRELOAD"] = os.environ["TRISPACE_ALLOC_PRELOAD"]
    env["TRISPACE_ALLOC_REPORT"] = report
    return env
