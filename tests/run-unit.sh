#!/bin/sh
# Run the unit-test programs given; each prints its own counts.
# Usage: sh tests/run-unit.sh B test ...
set -u
B=$1
shift
top=$(cd "$(dirname "$0")/.." && pwd)
SHARED=$top/../shared
export SHARED
fail=0 n=0
for t in "$@"; do
	n=$((n + 1))
	if ! "$t"; then
		echo "FAIL $t"
		fail=$((fail + 1))
	fi
done
echo "unit tests ($(basename "$B")): $((n - fail)) passed, $fail failed"
[ $fail -eq 0 ]
