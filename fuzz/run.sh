#!/usr/bin/env bash
# fuzz/run.sh BUILD_DIR SECONDS [HARNESS...]: runs each libFuzzer harness (default: every one with
# a seed corpus in fuzz/corpus) for SECONDS on a working copy of its seeds in BUILD_DIR/corpus, then
# prints one line per harness: executions, executions/s, coverage (cov: edges, ft: features) and
# the findings left in BUILD_DIR/artifacts. Exit status 1 when any harness found something.
# FUZZ_RUNS=N stops each harness after N executions instead (SECONDS 0: no time limit).
set -uo pipefail
cd "$(dirname "$0")/.."
build=$1
seconds=$2
shift 2
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for d in fuzz/corpus/*/; do harnesses+=("$(basename "$d")"); done
fi
mkdir -p "$build/artifacts" "$build/logs"
status=0
printf '%-20s %12s %10s %8s %8s %s\n' harness executions exec/s cov ft findings
for h in "${harnesses[@]}"; do
  work="$build/corpus/$h"
  mkdir -p "$work"
  log="$build/logs/$h.log"
  "$build/fuzz/fuzz_$h" -max_total_time="$seconds" -runs="${FUZZ_RUNS:--1}" -print_final_stats=1 -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="$build/artifacts/$h-" "$work" "fuzz/corpus/$h" >"$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  found=$(ls "$build/artifacts" | grep -c "^$h-" || true)
  printf '%-20s %12s %10s %8s %8s %s\n' "$h" "${runs:-?}" "${speed:-?}" "${cov:-?}" "${ft:-?}" "$found"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    grep -m3 -E 'ERROR|SUMMARY|terminate|deadly' "$log" | sed 's/^/    /'
  fi
done
exit $status
