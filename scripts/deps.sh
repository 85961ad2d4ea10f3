#!/usr/bin/env bash
# Installs the Debian 12 packages cog needs, only those missing; quiet and idempotent.
set -euo pipefail
pkgs=(
  build-essential cmake ninja-build ccache pkg-config
  libcaf-dev libssl-dev openssl
  libprotobuf-dev protobuf-compiler
  librocksdb-dev libeigen3-dev libopencv-dev nlohmann-json3-dev
  libmujoco-dev libegl-dev libegl1-mesa-dev libgl-dev libgl1-mesa-dri
  libgtest-dev libgmock-dev libbenchmark-dev
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
