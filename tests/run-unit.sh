#!/bin/sh
# Run the unit-test programs given.  Each one's output (its tables and
# its counts) goes to B/tests/NAME.log; its last line (the counts) is
# shown, and the whole log when it fails.  A test that reads the measured
# records (tests/data.sh) prints "NAME: SHARED not set, skipped" without
# them; those are gathered on one line.
# Usage: sh tests/run-unit.sh [-jN] B test ...
set -u
jobs=1
case ${1:-} in -j*) jobs=${1#-j}; shift ;; esac
case $jobs in ''|*[!0-9]*|0) echo "run-unit.sh: -j wants a count" >&2; exit 2 ;; esac
B=$1
shift
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
test_tmp unit
. "$top/tests/data.sh"
erkit_data "$tmp" || exit 1
bname=$(basename "$B")
echo "unit tests ($bname): $# programs, $jobs at a time"

# a worker runs the next test no other worker has claimed: its log, and
# its exit status in NAME.st
mkdir "$tmp/claim"
worker() {
	shift
	for t in "$@"; do
		name=$(basename "$t")
		mkdir "$tmp/claim/$name" 2>/dev/null || continue
		"$t" >"$(dirname "$t")/$name.log" 2>&1
		echo $? >"$tmp/$name.st"
	done
}
test_workers "$jobs" worker "$@"

fail=0 n=0 skipped=
for t in "$@"; do
	n=$((n + 1))
	name=$(basename "$t")
	log=$(dirname "$t")/$name.log
	st=$(cat "$tmp/$name.st")
	if [ "$st" != 0 ]; then
		cat "$log"
		echo "FAIL $t (exit $st; log in $log)"
		fail=$((fail + 1))
	else
		tail -n 1 "$log"
	fi
	for s in $(sed -n 's/^\([^:]*\): SHARED not set, skipped$/\1/p' "$log" |
	    tr ' ' '_'); do
		skipped="$skipped $name:$s"
	done
done
if [ -n "$skipped" ]; then
	echo "unit tests ($bname): skipped, no measured records ($ERKIT_DATA_HINT):$skipped"
fi
echo "unit tests ($bname): $((n - fail)) passed, $fail failed"
[ $fail -eq 0 ]
