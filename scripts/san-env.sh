#!/usr/bin/env bash
# Runs a command with the sanitizer options of `make test SAN=address|thread`
# (docs/sanitizers.md): stop at the first error, full stacks, cog's suppression files.
set -euo pipefail
dir="$(cd "$(dirname "$0")" && pwd)/sanitizers"
san="$1"
shift
case "$san" in
  address)
    export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1"
    export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$dir/ubsan.supp"
    export LSAN_OPTIONS="suppressions=$dir/lsan.supp:print_suppressions=0"
    ;;
  thread)
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$dir/tsan.supp:print_suppressions=0"
    ;;
  *)
    echo "san-env.sh: address or thread, not '$san'" >&2
    exit 2
    ;;
esac
exec "$@"
