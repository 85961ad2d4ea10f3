#!/usr/bin/env bash
# Installs the Debian 12 packages cog needs, only those missing; quiet and idempotent.
set -euo pipefail
here="$(dirname "$0")"
"$here/apt-install.sh" \
  build-essential cmake ninja-build ccache pkg-config \
  libcaf-dev libssl-dev openssl \
  libprotobuf-dev protobuf-compiler \
  librocksdb-dev libeigen3-dev libnanoflann-dev libcli11-dev libopencv-dev nlohmann-json3-dev \
  libmujoco-dev libegl-dev libegl1-mesa-dev libgl-dev libgl1-mesa-dri \
  libgtest-dev libgmock-dev libbenchmark-dev \
  libcpp-httplib-dev chromium
# The page (web/) is bundled with npm at build time: Debian's nodejs and npm unless a
# node and npm are there already (another packaging of node conflicts with Debian's npm).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  "$here/apt-install.sh" nodejs npm
fi
