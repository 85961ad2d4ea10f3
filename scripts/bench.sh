#!/usr/bin/env bash
# Runs every Google Benchmark binary; results go to BUILD/bench/NAME.json too.
set -euo pipefail
build=${1:-build}
mkdir -p "$build/bench"
export COG_BINARY_DIR="$(cd "$build" && pwd)" COG_SOURCE_DIR="$(pwd)"
for b in "$build"/bench_bin/*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name"
  "$b" --benchmark_out="$build/bench/$name.json" --benchmark_out_format=json
done
# The slow tests (ctest label "slow": the page taught pointing by a person, web/tests/page_teach.mjs).
echo "== slow tests"
(cd "$build" && ctest --output-on-failure -L slow)
