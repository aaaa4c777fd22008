#!/bin/sh
# make check's stages 2 to 6, once stage 1 has built obj and obj-san.
#
# Stage 5 (the examples of the README and the man pages) is the longest:
# a page's blocks run one after another, and erfit(1)'s and erpredict(1)'s
# fit models to the 185,594 measured records.  Stage 6 runs one program at
# a time.  So both start at once, beside stages 2 to 4, each writing to its
# own log; every stage's output is still printed in stage order, whole,
# when the stage's turn comes (and its end is waited for).  The first stage
# that fails ends the check (the others are stopped) with status 1.
#
# Usage: sh tests/check.sh JOBS  (with MAKE, SANOPT and SANCC from make)
set -u
jobs=${1:?usage: check.sh JOBS}
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top" || exit 2
: "${MAKE:=make}" "${SANOPT:?}" "${SANCC:?}"
log=$top/obj/check
mkdir -p "$log"

# background STAGE COMMAND...: run it, its output to $log/STAGE.log (its
# process id is then $!); in a process group of its own where setsid(1)
# is there, so that a failure elsewhere stops it and all it started
pids=
background() {
	_s=$1
	shift
	if command -v setsid >/dev/null 2>&1; then
		setsid -w "$@" >"$log/$_s.log" 2>&1 &
	else
		"$@" >"$log/$_s.log" 2>&1 &
	fi
	pids="$pids $!"
}
# collect STAGE PID: wait for it, print its output, fail if it failed
collect() {
	wait "$2"
	_st=$?
	cat "$log/$1.log"
	[ "$_st" = 0 ] || stop
}
halt() {
	for _p in $pids; do
		kill -TERM "-$_p" 2>/dev/null || kill -TERM "$_p" 2>/dev/null
	done
}
stop() {
	trap - EXIT
	halt
	exit 1
}
trap stop INT TERM
trap halt EXIT

background 5 sh tests/examples.sh -j"$jobs" obj
p5=$!
background 6 sh -c 'sh tests/property.sh obj &&
    sh tests/property.sh obj-san 4 && sh tests/rss.sh obj &&
    sh tests/valgrind.sh obj && sh scripts/check-figures.sh obj/bin'
p6=$!

echo "== check 2/6: unit tests and cases (obj)"
$MAKE -s run-tests B=obj || stop
echo "== check 3/6: the same under AddressSanitizer and UBSan (obj-san)"
$MAKE -s run-tests B=obj-san OPT="$SANOPT" CC="$SANCC" \
    CASEFLAGS='-x tests/sanitizer-slow' || stop
echo "== check 4/6: man pages: lint, options against --help, no project paths"
{ sh tests/lint-man.sh && sh tests/man-options.sh obj &&
    sh tests/man-paths.sh; } || stop
echo "== check 5/6: the examples of the README and the man pages (obj; started with stage 2)"
collect 5 "$p5"
echo "== check 6/6: properties, memory (rss, valgrind), figures (started with stage 2)"
collect 6 "$p6"
trap - EXIT
