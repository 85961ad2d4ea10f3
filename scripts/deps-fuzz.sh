#!/usr/bin/env bash
# `make fuzz` needs clang and its libFuzzer runtime (Debian 12: clang 14); installs them if missing.
set -euo pipefail
exec "$(dirname "$0")/apt-install.sh" clang libclang-rt-14-dev
