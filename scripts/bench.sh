#!/bin/sh
# make bench: each figure is a ratio against an alternative timed in the
# same run on the same file.  Usage: sh scripts/bench.sh BUILDDIR
set -u
B=${1:-obj}
top=$(cd "$(dirname "$0")/.." && pwd)
case $B in /*) ;; *) B=$top/$B ;; esac
tmp=$(mktemp -d "${TMPDIR:-/tmp}/erkit-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
PATH=$B/bin:$B/tests:$PATH
LC_ALL=C
export PATH LC_ALL tmp

# best of N wall-clock seconds of a command line (stdout to /dev/null)
best() {
	n=$1
	shift
	b=
	i=0
	while [ $i -lt "$n" ]; do
		s=$(date +%s.%N)
		sh -c "$*" >/dev/null || { echo "bench: failed: $*" >&2; exit 1; }
		t=$(echo "$(date +%s.%N) $s" | awk '{ printf "%.3f", $1 - $2 }')
		if [ -z "$b" ] || [ "$(echo "$t $b" | awk '{ print ($1 < $2) }')" = 1 ]
		then b=$t; fi
		i=$((i + 1))
	done
	echo "$b"
}

ratio() {
	echo "$1 $2" | awk '{ printf "%.2f", $1 / $2 }'
}

for s in "$top"/scripts/bench-*.sh; do
	. "$s"
done
