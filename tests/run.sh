#!/bin/sh
# End-to-end cases: each directory under tests/cases holds
#   cmd      a shell command line, run in an empty scratch directory (for
#            its temporary files) with the programs of build directory B
#            first on PATH and stdin from "input" (or /dev/null)
#   expout   the exact standard output expected (absent: not compared)
#   experr   the exact standard error expected (absent: must be empty)
#   status   the exit status expected (absent: 0)
# Usage: sh tests/run.sh B [case ...]
set -u
B=${1:?usage: run.sh BUILDDIR [case ...]}
shift
top=$(cd "$(dirname "$0")/.." && pwd)
case $B in /*) ;; *) B=$top/$B ;; esac
PATH=$B/bin:$B/tests:$PATH
LC_ALL=C
export PATH LC_ALL
SHARED=$top/../shared
export SHARED
tmp=$(mktemp -d "${TMPDIR:-/tmp}/erkit-cases.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

if [ $# -eq 0 ]; then
	set -- "$top"/tests/cases/*/
fi
pass=0 fail=0
for d in "$@"; do
	d=${d%/}
	case $d in /*) ;; *) d=$top/tests/cases/$d ;; esac
	name=$(basename "$d")
	[ -f "$d/cmd" ] || continue
	in=/dev/null
	[ -f "$d/input" ] && in=$d/input
	want=0
	[ -f "$d/status" ] && want=$(cat "$d/status")
	rm -rf "$tmp/work"
	mkdir "$tmp/work"
	(cd "$tmp/work" && sh "$d/cmd" <"$in" >"$tmp/out" 2>"$tmp/err")
	got=$?
	ok=1
	if [ "$got" != "$want" ]; then
		echo "FAIL $name: exit status $got, expected $want"
		ok=0
	fi
	if [ -f "$d/expout" ] && ! cmp -s "$tmp/out" "$d/expout"; then
		echo "FAIL $name: standard output differs:"
		diff "$d/expout" "$tmp/out" | head -20
		ok=0
	fi
	experr=/dev/null
	[ -f "$d/experr" ] && experr=$d/experr
	if ! cmp -s "$tmp/err" "$experr"; then
		echo "FAIL $name: standard error differs:"
		diff "$experr" "$tmp/err" | head -20
		ok=0
	fi
	if [ $ok = 1 ]; then
		pass=$((pass + 1))
	else
		fail=$((fail + 1))
	fi
done
echo "cases ($(basename "$B")): $pass passed, $fail failed"
[ $fail -eq 0 ]
