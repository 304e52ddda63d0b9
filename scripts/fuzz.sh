#!/usr/bin/env bash
# Runs each libFuzzer harness built in BUILD (make fuzz) for FUZZ_SECONDS, one at a time, from its
# committed seed corpus (tests/fuzz/corpus/<harness>, read only) plus a working corpus in
# BUILD/corpus/<harness> that keeps what it learns between runs. Crashing inputs land in
# BUILD/artifacts/; add each to the committed corpus once fixed. Prints one line per harness:
# executions, seconds and the outcome. Exits non-zero when any harness found something.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-fuzz}
seconds=${FUZZ_SECONDS:-180}
only=${FUZZ_ONLY:-}
export TRISPACE_SOURCE_DIR=$PWD
# ASan's default 256 MB quarantine makes nearly every allocation touch a fresh page, and page
# faults are dear on this VM: a third of the wall time on the CASPR readers. 16 MB still catches a
# use after free within the same input.
export ASAN_OPTIONS=${ASAN_OPTIONS:-quarantine_size_mb=16}
# The file-based harnesses (CASPR, study) write every input to a temporary file. On ext4 a file that
# is truncated and rewritten is flushed to disk when it is closed (auto_da_alloc), and
# fuzz_caspr_bodies spent a third of its time waiting on the disk: 315221 executions in 180 CPU s
# of a 300 s run, against 747610 in 282 CPU s with the files in memory (2026-12-19).
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
status=0
mkdir -p "$build/artifacts" "$build/logs"
for seeds in tests/fuzz/corpus/*/; do
  name=$(basename "$seeds")
  if [ -n "$only" ] && [ "$name" != "$only" ]; then continue; fi
  work="$build/corpus/$name"
  mkdir -p "$work"
  log="$build/logs/$name.log"
  # rss_limit: a reader must not need more than 2 GB for an input of a few kB.
  "$build/tests/fuzz/$name" "$work" "$seeds" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    -max_len=16384 -artifact_prefix="$build/artifacts/$name-" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  # Executions and seconds as libFuzzer counted them (a run that found something stops early).
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  took=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o '[0-9]* second' | grep -o '[0-9]*' | tail -1)
  if [ $rc -eq 0 ]; then outcome=clean; else outcome="FOUND (exit $rc; see $log and $build/artifacts/)"; status=1; fi
  echo "fuzz: $name: ${runs:-?} executions in ${took:-at most $seconds} s: $outcome"
done
exit $status
