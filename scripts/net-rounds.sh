#!/usr/bin/env bash
# Alternating rounds of the node-to-node round trip, one benchmark per process:
#   scripts/net-rounds.sh [BUILD] [ROUNDS] [BENCHMARK...]
# prints, per round, the load average and each benchmark's p50 / p99 (µs).
set -euo pipefail
build=${1:-build}
rounds=${2:-5}
shift $(( $# > 2 ? 2 : $# ))
benches=("$@")
[ ${#benches[@]} -eq 0 ] && benches=(BM_NetTcpFloor BM_NetRos1 BM_NetRawCafTuned BM_NetCogTuned)
export COG_BINARY_DIR="$(cd "$build" && pwd)"
echo "round load ${benches[*]}"
for r in $(seq "$rounds"); do
  row="$r $(cut -d' ' -f1 /proc/loadavg)"
  for b in "${benches[@]}"; do
    all=$("$build/bench_bin/net_roundtrip_bench" --benchmark_filter="^$b/" 2>&1) || echo "round $r $b: exit $?" >&2
    # (from the whole output: a node's "peer b lost" can land inside the result line)
    p50=$(sed -n 's/.*p50_us=\([0-9.k]*\).*/\1/p' <<<"$all")
    p99=$(sed -n 's/.*p99_us=\([0-9.k]*\).*/\1/p' <<<"$all")
    [ -n "$p50" ] || echo "round $r $b: $(tail -3 <<<"$all")" >&2
    row+=" ${p50:-?}/${p99:-?}"
  done
  echo "$row"
done
