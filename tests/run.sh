#!/bin/sh
# End-to-end cases: each directory under tests/cases holds
#   cmd      a shell command line, run in an empty scratch directory (for
#            its temporary files) with the programs of build directory B
#            first on PATH and stdin from "input" (or /dev/null)
#   expout   the exact standard output expected (absent: not compared)
#   experr   the exact standard error expected (absent: must be empty)
#   status   the exit status expected (absent: 0)
# A cmd that reads the measured records names them as $SHARED/data/...
# (or $ERKIT_DATA/...); without the records (tests/data.sh) such a case is
# skipped, and named on one line.
#
# Usage: sh tests/run.sh [-jN] [-x FILE] B [case ...]
#   -jN  run N cases at a time (default 1; make check uses -j2).  The
#        slowest cases of the last full run (B/tests/case-times) start
#        first.  Failures are reported as they happen, a progress line
#        every 50 cases, and last the line "cases (B): N passed, N failed".
#   -x FILE  leave out the cases FILE names (one a line, # comments), and
#        name them on one line (make check's sanitizer pass leaves the
#        slowest to make check-all).
set -u
jobs=1 leave=
while [ $# -gt 0 ]; do
	case $1 in
	-j)	jobs=${2:?}; shift 2 ;;
	-j*)	jobs=${1#-j}; shift ;;
	-x)	leave=${2:?}; shift 2 ;;
	*)	break ;;
	esac
done
case $jobs in ''|*[!0-9]*|0) echo "run.sh: -j wants a count" >&2; exit 2 ;; esac
B=${1:?usage: run.sh [-jN] BUILDDIR [case ...]}
shift
top=$(cd "$(dirname "$0")/.." && pwd)
case $B in /*) ;; *) B=$top/$B ;; esac
PATH=$B/bin:$B/tests:$PATH
LC_ALL=C
export PATH LC_ALL
tmp=$(mktemp -d "${TMPDIR:-/tmp}/erkit-cases.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM
. "$top/tests/data.sh"
erkit_data "$tmp" || exit 1
bname=$(basename "$B")

full=0
if [ $# -eq 0 ]; then
	full=1
	set -- "$top"/tests/cases/*/
fi
# the case directories, the slowest known first (unknown ones first of all)
for d in "$@"; do
	d=${d%/}
	case $d in /*) ;; *) d=$top/tests/cases/$d ;; esac
	[ -f "$d/cmd" ] || continue
	if [ -n "$leave" ] && sed 's/#.*//' "$leave" | grep -qx "[ 	]*$(basename "$d")[ 	]*"; then
		echo "$(basename "$d")" >>"$tmp/left"
		continue
	fi
	printf '%s\n' "$d"
done >"$tmp/dirs"
times=$B/tests/case-times
if [ -f "$times" ]; then
	awk 'NR == FNR { t[$1] = $2; next }
	    { n = $0; sub(/.*\//, "", n); print (n in t ? t[n] : 1e9), FNR, $0 }' \
	    "$times" "$tmp/dirs" | sort -k1,1nr -k2,2n | cut -d' ' -f3- \
	    >"$tmp/list"
else
	cp "$tmp/dirs" "$tmp/list"
fi
total=$(wc -l <"$tmp/list" | tr -d ' ')
mkdir "$tmp/claim" "$tmp/res"
: >"$tmp/done"
if [ "$jobs" -gt 1 ] || [ "$total" -gt 50 ]; then
	echo "cases ($bname): $total cases, $jobs at a time"
fi

# run_case DIR WORK: the result in $tmp/res/NAME: "pass", "fail" or
# "skip", the seconds taken, then any messages
run_case() {
	d=$1 w=$2
	name=$(basename "$d")
	res=$tmp/res/$name
	if [ -z "$ERKIT_DATA" ] &&
	    grep -q 'SHARED\|ERKIT_DATA' "$d/cmd"; then
		echo "skip 0" >"$res"
		return
	fi
	in=/dev/null
	[ -f "$d/input" ] && in=$d/input
	want=0
	[ -f "$d/status" ] && want=$(cat "$d/status")
	rm -rf "$w/work"
	mkdir "$w/work"
	t0=$(date +%s)
	(cd "$w/work" && sh "$d/cmd" <"$in" >"$w/out" 2>"$w/err")
	got=$?
	t1=$(date +%s)
	: >"$w/msg"
	if [ "$got" != "$want" ]; then
		echo "FAIL $name: exit status $got, expected $want" >>"$w/msg"
	fi
	if [ -f "$d/expout" ] && ! cmp -s "$w/out" "$d/expout"; then
		{ echo "FAIL $name: standard output differs:"
		  diff "$d/expout" "$w/out" | head -20; } >>"$w/msg"
	fi
	experr=/dev/null
	[ -f "$d/experr" ] && experr=$d/experr
	if ! cmp -s "$w/err" "$experr"; then
		{ echo "FAIL $name: standard error differs:"
		  diff "$experr" "$w/err" | head -20; } >>"$w/msg"
	fi
	if [ -s "$w/msg" ]; then
		{ echo "fail $((t1 - t0))"; cat "$w/msg"; } >"$res"
		sed 1d "$res"
	else
		echo "pass $((t1 - t0))" >"$res"
	fi
}

# a worker takes the next case no other worker has claimed
worker() {
	w=$tmp/w$1
	mkdir "$w"
	while read -r d; do
		mkdir "$tmp/claim/$(basename "$d")" 2>/dev/null || continue
		run_case "$d" "$w"
		echo x >>"$tmp/done"
		n=$(wc -l <"$tmp/done" | tr -d ' ')
		if [ $((n % 50)) -eq 0 ] && [ "$n" -lt "$total" ] &&
		    mkdir "$tmp/claim/.$n" 2>/dev/null; then
			echo "cases ($bname): $n of $total done"
		fi
	done <"$tmp/list"
}

i=1
while [ $i -le "$jobs" ]; do
	worker $i &
	i=$((i + 1))
done
wait

pass=0 fail=0 skipped=
for r in "$tmp"/res/*; do
	[ -f "$r" ] || continue
	case $(head -c 4 "$r") in
	pass) pass=$((pass + 1)) ;;
	fail) fail=$((fail + 1)) ;;
	skip) skipped="$skipped $(basename "$r")" ;;
	esac
done
if [ "$full" = 1 ] && [ -z "$skipped" ] && [ -d "$B/tests" ]; then
	for r in "$tmp"/res/*; do
		printf '%s %s\n' "$(basename "$r")" "$(sed -n '1s/^[a-z]* //p' "$r")"
	done >"$times.tmp" && mv "$times.tmp" "$times"
fi
if [ -f "$tmp/left" ]; then
	echo "cases ($bname): left to make check-all:" $(cat "$tmp/left")
fi
if [ -n "$skipped" ]; then
	echo "cases ($bname): skipped, no measured records ($ERKIT_DATA_HINT):$skipped"
fi
echo "cases ($bname): $pass passed, $fail failed"
[ $fail -eq 0 ]
