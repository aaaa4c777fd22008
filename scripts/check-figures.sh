#!/bin/sh
# make check's figure test: run figure pipelines of the report with the
# programs of BINDIR on the project's own data/ (not ../shared/data): by
# default one or two figures per program (a few seconds), with
# ERKIT_CHECK_ALL=1 every figure of the report that data/ can make.  Each
# PNG is drawn with gnuplot and checked: it exists, is a PNG (signature
# and IHDR chunk), has the size plot.sh asks for and is not trivially
# small (a blank canvas of that size is ~5 kB).
# Without gnuplot it says so and passes, unless ERKIT_NEED_GNUPLOT=1.
# Usage: sh scripts/check-figures.sh BINDIR
set -u
[ $# -eq 1 ] || { echo "usage: check-figures.sh BINDIR" >&2; exit 2; }
top=$(cd "$(dirname "$0")/.." && pwd)
case $1 in /*) bin=$1 ;; *) bin=$(pwd)/$1 ;; esac
if ! command -v "${GNUPLOT:-gnuplot}" >/dev/null 2>&1; then
	echo "check-figures: gnuplot not found; figures not checked"
	[ "${ERKIT_NEED_GNUPLOT:-0}" = 1 ] && exit 1
	exit 0
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/erkit-figs.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
# the report's Makefile does the work, into a scratch report directory,
# without the shared records; only the PNGs are checked here
figs='fig-3.3 fig-3.7 fig-6.2 fig-6.25 fig-6.27 fig-6.33 fig-B.9'
[ "${ERKIT_CHECK_ALL:-0}" = 1 ] && figs=$(sed -n 's/^FIGS = //p; s/^	fig-/fig-/p' "$top/scripts/report.mk" | tr -d '\\' | tr ' ' '\n' |
	grep '^fig-' | grep -v -e mr-quake -e ctl- | sort -u)
pngs=$(for f in $figs; do printf ' %s/%s.png' "$tmp/r" "$f"; done)
if ! (cd "$top" && make -s -j2 -f scripts/report.mk BIN="$bin" R="$tmp/r" \
	SHARED="$tmp/none" $pngs >"$tmp/log" 2>&1); then
	echo "FAIL check-figures: the figure pipelines failed:"
	tail -20 "$tmp/log"
	exit 1
fi
pass=0 fail=0
for f in $figs; do
	p=$tmp/r/$f.png
	why=
	if [ ! -s "$p" ]; then why="missing"
	else
		# signature 89 50 4e 47 0d 0a 1a 0a, then the IHDR chunk: width, height
		sig=$(od -An -tx1 -N16 "$p" | tr -d ' \n')
		dims=$(od -An -tu1 -j16 -N8 "$p" | awk '{ print $1*16777216+$2*65536+$3*256+$4 "x" $5*16777216+$6*65536+$7*256+$8 }')
		size=$(wc -c <"$p" | tr -d ' ')
		case $sig in
		89504e470d0a1a0a0000000d49484452) ;;
		*) why="not a PNG (starts $sig)" ;;
		esac
		[ -z "$why" ] && [ "$dims" != 960x640 ] && why="size $dims, not 960x640"
		[ -z "$why" ] && [ "$size" -lt 15000 ] && why="only $size bytes: nearly empty"
	fi
	if [ -n "$why" ]; then echo "FAIL check-figures: $f.png: $why"; fail=$((fail + 1))
	else pass=$((pass + 1)); fi
done
echo "figures: $pass passed, $fail failed"
[ $fail -eq 0 ]
