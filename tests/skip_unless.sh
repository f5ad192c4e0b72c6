#!/bin/sh
# Usage: skip_unless.sh CONDITION REASON BINARY ARGS...
# Runs BINARY ARGS where the shell condition CONDITION holds; elsewhere prints "skipped: REASON"
# and exits 77, which ctest (SKIP_RETURN_CODE 77) shows as skipped, not passed. For the test
# cases that need what not every machine has (TeX Live, an AVX2 CPU, the thesis text): their
# suites keep them disabled, and ctest runs each through this by name.
condition=$1
reason=$2
shift 2
if ! sh -c "$condition" >/dev/null 2>&1; then
  echo "skipped: $reason"
  exit 77
fi
exec "$@"
