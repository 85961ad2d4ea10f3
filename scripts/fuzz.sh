#!/usr/bin/env bash
# Runs each libFuzzer target of fuzz/ for RUNS inputs from its seed corpus (fuzz/corpus/<t>/,
# copied: the repository's seeds stay as they are) and writes OUT/summary.json with, per
# target, the inputs run and the crashes, leaks and timeouts found (docs/fuzzing.md); a
# target run again replaces its own entry only.
# Usage: scripts/fuzz.sh FUZZ_BUILD OUT RUNS [TARGET...]; FUZZ_SECONDS=S also stops each
# target after S seconds (a slow target then reports the inputs it reached).
set -uo pipefail
bin="$1/fuzz"
out="$2"
runs="$3"
shift 3
src="$(cd "$(dirname "$0")/.." && pwd)/fuzz/corpus"
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(payload_fuzz control_fuzz rack_fuzz scenario_fuzz checkpoint_fuzz cli_fuzz)
mkdir -p "$out"
supp="$(cd "$(dirname "$0")" && pwd)/sanitizers"
# UBSan is recoverable in these builds (its suppressions apply); any other report stops the run.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
export ASAN_OPTIONS="detect_leaks=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp"
status=0
for t in "${targets[@]}"; do
  work="$out/$t"
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp "$src/$t"/* "$work/corpus/" 2>/dev/null || true
  # Targets that keep a node or a database across inputs allocate for later inputs: their
  # leaks are checked once, at exit (per-input checks would stop the world every input).
  case "$t" in
    control_fuzz|checkpoint_fuzz) leakcheck="-detect_leaks=0" ;;
    *) leakcheck="-detect_leaks=1" ;;
  esac
  start=$(date +%s)
  # Stops at the first crash, leak or timeout (its input is kept in artifacts/).
  "$bin/$t" -runs="$runs" ${FUZZ_SECONDS:+-max_total_time=$FUZZ_SECONDS} -timeout=10 -rss_limit_mb=3072 -print_final_stats=1 $leakcheck \
    -artifact_prefix="$work/artifacts/" "$work/corpus" >"$work/log" 2>&1
  rc=$?
  secs=$(( $(date +%s) - start ))
  inputs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' | tail -1)
  leaks=$(grep -c 'ERROR: LeakSanitizer' "$work/log")
  timeouts=$(grep -c 'ERROR: libFuzzer: timeout' "$work/log")
  crashes=$(ls "$work/artifacts" | grep -c '^crash-')
  [ "$rc" -ne 0 ] && [ "$leaks$timeouts$crashes" = "000" ] && crashes=1  # died some other way
  [ "$rc" -ne 0 ] && status=1
  echo "$t: ${inputs:-0} inputs in ${secs} s, crashes $crashes, leaks $leaks, timeouts $timeouts (log: $work/log)"
  echo "\"$t\": {\"inputs\": ${inputs:-0}, \"crashes\": $crashes, \"leaks\": $leaks, \"timeouts\": $timeouts, \"seconds\": $secs}" >"$work/entry"
done
# The summary holds every target run into OUT so far (targets can be run one at a time).
json="{"
sep=""
for e in "$out"/*/entry; do
  [ -f "$e" ] || continue
  json+="$sep$(cat "$e")"
  sep=", "
done
echo "$json}" >"$out/summary.json"
echo "summary: $out/summary.json"
exit $status
