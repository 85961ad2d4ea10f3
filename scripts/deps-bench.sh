#!/usr/bin/env bash
# What `make bench` needs beyond scripts/deps.sh: ROS 1 (roscpp, std_msgs, rosmaster) for
# net_roundtrip_bench's in-run baseline BM_NetRos1. Quiet and idempotent; if it cannot be
# installed, the benchmarks run without that baseline.
set -uo pipefail
"$(dirname "$0")/apt-install.sh" libroscpp-dev libstd-msgs-dev python3-rosmaster ||
  echo "ROS 1 not installed: net_roundtrip_bench runs without BM_NetRos1"
exit 0
