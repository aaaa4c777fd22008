#!/bin/sh
# End-to-end cases.  Each case is a directory tests/cases/PROG/NAME:
# PROG the program it tests (erflow, erdamp, ertransient, erfit,
# erpredict, erident, ercontrol; common for the front end and record
# layer every program shares, run through the test filter passthru and
# the number printer reprint of tests/tools, or through all the
# programs).  A case that runs several programs belongs to the one it
# checks.  NAME says what is checked and never repeats PROG; it starts
# with bad- when the case is about input, options or conditions the
# program must refuse or report (the messages, the exit status, what it
# writes before it stops), and has no prefix when it checks results (odd
# but valid input included).  The directory holds
#   cmd      a shell script whose first line is a comment saying what the
#            case checks (the runner refuses a case without one, and a
#            first line "#!..." or "#" alone); it runs
#            in an empty scratch directory (for its temporary files) with
#            the programs of build directory B first on PATH, stdin from
#            "input" (or /dev/null), and CASES set to tests/cases, which
#            holds what several cases share: the reference damper's
#            erdamp options, . "$CASES/reference-damper.sh" (sets
#            DAMPER), and a hand-written erfit model, cp "$CASES/hand.model" .
#   expout   the exact standard output expected (absent: not compared)
#   experr   the exact standard error expected (absent: must be empty)
#   status   the exit status expected (absent: 0)
# A cmd that reads the measured records names them as $SHARED/data/...
# (or $ERKIT_DATA/...); without the records (tests/data.sh) such a case is
# skipped, and named on one line.
#
# Usage: sh tests/run.sh [-jN] [-x FILE] B [CASE ...]
#        sh tests/run.sh --update [B] [CASE ...]
#   CASE is PROG/NAME (erflow/bad-h), PROG alone (all of its cases), or a
#        case's directory; none: every case.
#   -jN  run N cases at a time (default 1; make check uses -j2).  The
#        slowest cases of the last full run (B/tests/case-times) start
#        first.  Failures are reported as they happen, a progress line
#        every 50 cases, and last the line "cases (B): N passed, N failed".
#   -x FILE  leave out the cases FILE names (PROG/NAME, one a line, #
#        comments), and name them on one line (make check's sanitizer
#        pass leaves the slowest to make check-all).
#   --update  run the cases (B: obj unless given) and write what
#        the programs now do as their expected output: expout (where the
#        case has one, or has no expected file yet), experr (removed when
#        standard error is empty) and status (removed when 0, or left at
#        0 if the case had it).  For a change of output a person has
#        reviewed: read `git diff tests/cases` line by line before
#        committing, since whatever the programs print becomes the truth.
set -u
jobs=1 leave= update=0
while [ $# -gt 0 ]; do
	case $1 in
	-j)	jobs=${2:?}; shift 2 ;;
	-j*)	jobs=${1#-j}; shift ;;
	-x)	leave=${2:?}; shift 2 ;;
	--update) update=1; shift ;;
	*)	break ;;
	esac
done
case $jobs in ''|*[!0-9]*|0) echo "run.sh: -j wants a count" >&2; exit 2 ;; esac
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
cases=$top/tests/cases
if [ "$update" = 1 ]; then
	if [ $# -gt 0 ] && [ -d "$1/bin" ]; then
		B=$1; shift
	else
		B=obj
	fi
else
	B=${1:?usage: run.sh [-jN] [-x FILE] BUILDDIR [case ...]; run.sh --update [BUILDDIR] [case ...]}
	shift
fi
test_builddir
test_path
CASES=$cases
export CASES
test_tmp cases
. "$top/tests/data.sh"
erkit_data "$tmp" || exit 1
bname=$(basename "$B")

# every case directory is tests/cases/PROG/NAME; a cmd elsewhere there
# (a case not yet placed in its program's folder) is refused
for c in "$cases"/*/cmd; do
	[ -f "$c" ] || continue
	echo "run.sh: tests/cases/${c#"$cases"/}: a case goes in its program's folder, tests/cases/PROG/NAME" >&2
	exit 2
done
full=0
if [ $# -eq 0 ]; then
	full=1
	set -- "$cases"/*/*/
fi
# the case directories as PROG/NAME, a program's folder as its cases
for d in "$@"; do
	d=${d%/}
	case $d in /*) ;; *) [ -d "$d" ] && [ ! -d "$cases/$d" ] &&
	    d=$(pwd)/$d || d=$cases/$d ;; esac
	if [ ! -f "$d/cmd" ] && [ -d "$d" ]; then
		for s in "$d"/*/; do
			[ -f "$s/cmd" ] && printf '%s\n' "${s%/}"
		done
	else
		printf '%s\n' "$d"
	fi
done >"$tmp/named"
: >"$tmp/dirs"
bad=0
while read -r d; do
	name=${d#"$cases"/}
	if [ "$name" = "$d" ] || [ ! -f "$d/cmd" ]; then
		echo "run.sh: no case $d (a case is tests/cases/PROG/NAME with a cmd)" >&2
		bad=1
		continue
	fi
	case $name in */*/*|*/) echo "run.sh: tests/cases/$name: a case is tests/cases/PROG/NAME" >&2
		bad=1; continue ;; esac
	if ! head -n 1 "$d/cmd" | grep -q '^#[ 	]*[^ 	!]'; then
		echo "run.sh: tests/cases/$name/cmd: the first line must be a comment saying what the case checks" >&2
		bad=1
		continue
	fi
	if [ -n "$leave" ] && sed 's/#.*//' "$leave" | grep -qx "[ 	]*$name[ 	]*"; then
		echo "$name" >>"$tmp/left"
		continue
	fi
	printf '%s\n' "$d" >>"$tmp/dirs"
done <"$tmp/named"
[ "$bad" = 0 ] || exit 2
times=$B/tests/case-times
if [ -f "$times" ]; then
	awk -v c="$cases/" 'NR == FNR { t[$1] = $2; next }
	    { n = substr($0, length(c) + 1)
	      print (n in t ? t[n] : 1e9), FNR, $0 }' \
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

# run_case DIR WORK: the result in $tmp/res/KEY (PROG+NAME): "pass",
# "fail", "skip" or "updated", the seconds taken, then any messages
run_case() {
	d=$1 w=$2
	name=${d#"$cases"/}
	res=$tmp/res/$(echo "$name" | tr / +)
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
	if [ "$update" = 1 ]; then
		update_case "$d"
		echo "updated $((t1 - t0))" >"$res"
		return
	fi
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

# update_case DIR: what the case's run wrote ($w/out, $w/err, $got)
# becomes its expected output
update_case() {
	if [ -f "$1/expout" ] ||
	    { [ ! -f "$1/experr" ] && [ ! -f "$1/status" ]; }; then
		cp "$w/out" "$1/expout"
	fi
	if [ -s "$w/err" ]; then
		cp "$w/err" "$1/experr"
	else
		rm -f "$1/experr"
	fi
	if [ "$got" != 0 ] || [ -f "$1/status" ]; then
		echo "$got" >"$1/status"
	fi
	if [ "$got" = 0 ] && [ "$want" != 0 ]; then
		rm -f "$1/status"
	fi
}

# a worker takes the next case no other worker has claimed
worker() {
	w=$tmp/w$1
	mkdir "$w"
	while read -r d; do
		mkdir "$tmp/claim/$(echo "${d#"$cases"/}" | tr / +)" 2>/dev/null ||
		    continue
		run_case "$d" "$w"
		echo x >>"$tmp/done"
		n=$(wc -l <"$tmp/done" | tr -d ' ')
		if [ $((n % 50)) -eq 0 ] && [ "$n" -lt "$total" ] &&
		    mkdir "$tmp/claim/.$n" 2>/dev/null; then
			echo "cases ($bname): $n of $total done"
		fi
	done <"$tmp/list"
}

test_workers "$jobs" worker

pass=0 fail=0 skipped= updated=
for r in "$tmp"/res/*; do
	[ -f "$r" ] || continue
	n=$(basename "$r" | tr + /)
	case $(head -c 4 "$r") in
	pass) pass=$((pass + 1)) ;;
	fail) fail=$((fail + 1)) ;;
	skip) skipped="$skipped $n" ;;
	upda) updated="$updated $n" ;;
	esac
done
if [ "$full" = 1 ] && [ -z "$skipped" ] && [ -d "$B/tests" ]; then
	for r in "$tmp"/res/*; do
		printf '%s %s\n' "$(basename "$r" | tr + /)" \
		    "$(sed -n '1s/^[a-z]* //p' "$r")"
	done >"$times.tmp" && mv "$times.tmp" "$times"
fi
if [ -f "$tmp/left" ]; then
	echo "cases ($bname): left to make check-all:" $(cat "$tmp/left")
fi
if [ -n "$skipped" ]; then
	echo "cases ($bname): skipped, no measured records ($ERKIT_DATA_HINT):$skipped"
fi
if [ "$update" = 1 ]; then
	echo "cases ($bname): expected output rewritten:${updated:- none}"
	echo "cases ($bname): read git diff tests/cases before committing"
	[ -z "$skipped" ]
	exit
fi
echo "cases ($bname): $pass passed, $fail failed"
[ $fail -eq 0 ]
