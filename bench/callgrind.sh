#!/usr/bin/env bash
# Instructions per iteration of a Google Benchmark, counted by callgrind: a figure that does not
# move with the load on a shared machine (wall time does). docs/performance.md, "Instruction counts".
#
#   bench/callgrind.sh BENCH_BINARY FILTER [FUNCTION]
#
#   BENCH_BINARY  e.g. build/bench/bench_qp
#   FILTER        a --benchmark_filter regex, e.g. '^recorded/SpiderArm_rose/ours_warm$'
#   FUNCTION      count only inside this function, given as the start of its demangled name, e.g.
#                 'trispace::qp::Solver::solve(' or 'trispace::ReactiveController::step(' or
#                 'qpgen2_'; default: the whole benchmark loop (copies and clock reads included)
#
# Counts only inside benchmark::RunSpecifiedBenchmarks (the runs bench_qp and bench_controller
# simulate and record first are left out) and prints the iterations and Ir / iteration. The Ir
# are summed over every benchmark the filter matches, so give a filter that matches one. The
# iteration count must be fixed: the recorded/ and controlStep/ benchmarks set theirs (one pass
# over the run per repetition); others run with --benchmark_min_time=0 (one iteration). Recording
# under valgrind is slow (the 8S neck takes minutes): TRISPACE_RECORDINGS=DIR reads DIR/<run>.tsqp
# instead (bench/recorded_runs.hpp). Example:
#   bench/callgrind.sh build/bench/bench_qp '^recorded/SpiderArm_rose/ours_warm' 'trispace::qp::Solver::solve('
set -euo pipefail

if [ $# -lt 2 ]; then
  sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
bin=$1
filter=$2
func=${3:-}
command -v valgrind >/dev/null || { echo "callgrind.sh: valgrind not found (Debian: valgrind)" >&2; exit 1; }

# The overload that runs the benchmarks (the others forward to it: a pattern matching them all
# would toggle the collection off again inside).
loop='benchmark::RunSpecifiedBenchmarks(benchmark::BenchmarkReporter*, benchmark::BenchmarkReporter*, std::*'
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" --collect-atstart=no \
  "--toggle-collect=$loop" "$bin" "--benchmark_filter=$filter" --benchmark_min_time=0 \
  --benchmark_out="$work/result.json" --benchmark_out_format=json >"$work/stdout.txt" 2>"$work/valgrind.txt" || {
  cat "$work/valgrind.txt" >&2
  exit 1
}

if [ ! -s "$work/result.json" ]; then
  echo "callgrind.sh: the benchmark wrote no result:" >&2
  cat "$work/stdout.txt" >&2
  exit 1
fi
callgrind_annotate --inclusive=yes --threshold=100 "$work/callgrind.out" >"$work/annotate.txt"
python3 - "$work/result.json" "$work/callgrind.out" "$work/annotate.txt" "$func" <<'EOF'
import json, re, sys
result, out, annotate, func = sys.argv[1:5]
runs = [b for b in json.load(open(result))["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
if not runs:
    sys.exit("callgrind.sh: the filter matched no benchmark")
ir = None
for line in open(out):
    m = re.match(r"(totals|summary):\s+(\d+)", line)
    if m:
        ir = int(m.group(2))
if ir is None:
    sys.exit("callgrind.sh: no instruction total in the callgrind output")
if func:
    # Lines of callgrind_annotate: "  976,703,787 (83.32%)  file:function [object]".
    ir = None
    for line in open(annotate):
        m = re.match(r"\s*([\d,]+)\s+\([\d.]+%\)\s+[^:]*:(.*)$", line)
        if m and m.group(2).startswith(func):
            ir = (ir or 0) + int(m.group(1).replace(",", ""))
    if ir is None:
        sys.exit(f"callgrind.sh: no function starting with {func!r} ran")
iterations = {}
for b in runs:
    iterations[b["run_name"]] = iterations.get(b["run_name"], 0) + int(b["iterations"])
total = sum(iterations.values())
for name, n in iterations.items():
    print(f"{name}: {n} iterations")
print(f"Ir inside {func or 'the benchmark loop'}: {ir}")
print(f"Ir / iteration: {ir / total:.0f}")
EOF
