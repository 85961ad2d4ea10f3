#!/usr/bin/env bash
# The node's loops with the page's streams open vs closed (docs/benchmarks.md "The page"):
# a stand-in robot at --time-scale K, a `lag` module on body:STATE.hand reporting the rate
# its messages arrive at (robot Hz; 50 when the body's loop keeps up), and the node's CPU,
# for S wall seconds with no stream open, then with N streams of 50 Hz ports open as the
# page opens them (server-sent events, read by curl).
# Usage: web/tests/page_load.sh [BUILD] [K] [N] [S]
set -euo pipefail
build=${1:-build}; k=${2:-10}; n=${3:-10}; s=${4:-20}
cog="$build/bin/cog"
port=$((20000 + RANDOM % 20000)); http=$((port + 1))
"$cog" node --insecure --listen 127.0.0.1:$port --robot --body kinematic --time-scale "$k" --http 127.0.0.1:$http >/dev/null 2>&1 &
node=$!
trap 'kill $node 2>/dev/null; kill $(jobs -p) 2>/dev/null || true' EXIT
sleep 3
"$cog" sok spawn lag lag/hand type=cog.msg.Vector --node 127.0.0.1:$port >/dev/null
"$cog" sok connect body:STATE.hand lag/hand:STATE.in --node 127.0.0.1:$port >/dev/null
cpu() { awk '{print $14 + $15}' /proc/$node/stat; }
measure() {
  local c0 t0 c1 t1
  c0=$(cpu); t0=$(date +%s.%N)
  sleep "$s"
  c1=$(cpu); t1=$(date +%s.%N)
  local status
  status=$("$cog" sok ls --json --node 127.0.0.1:$port | grep -o '"status": "n=[^"]*' | head -1 | cut -d'"' -f4)
  echo "$1: node CPU $(echo "($c1 - $c0) / $(getconf CLK_TCK) / ($t1 - $t0) * 100" | bc -l | cut -c1-5)%, lag/hand $status"
}
measure "closed"
ports=(body:STATE.hand body:STATE.arm body:STATE.tactile body:STATE.visual movers/hand:CMD.muscles emo/happy:STATE.reward)
for i in $(seq 1 "$n"); do
  p=${ports[$(( (i - 1) % ${#ports[@]} ))]}
  curl -sN "http://127.0.0.1:$http/api/stream?port=$p" >/dev/null &
done
sleep 1
measure "$n streams open"
