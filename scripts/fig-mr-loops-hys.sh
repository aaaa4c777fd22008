#!/bin/sh
# Force-velocity and force-displacement loops of the measured MR damper
# (mr-sine) against the static Chebyshev model of f(x, v, I) (erfit) and
# Spencer's modified Bouc-Wen model (erident hysteresis), both applied by
# erpredict to each whole record (Spencer's state integrated from its
# start); the table keeps the records with T0 <= t <= T1 of each (a cycle
# of the test at its full amplitude: the tests ramp up and down).
# Writes test (the record's name without sine- and .csv), t, x, v, f,
# f_static, f_spencer, one gnuplot data set per record.
# Usage: sh scripts/fig-mr-loops-hys.sh STATIC SPENCER RECORD T0 T1 [RECORD T0 T1 ...] > table.csv
#   e.g. sh scripts/fig-mr-loops-hys.sh mr-sine.model spencer.model \
#            ../shared/data/mr-sine/sine-10mm-1Hz-0.5A.csv 8 9
set -eu
. "$(dirname "$0")/figlib.sh"
[ $# -ge 5 ] && [ $((($# - 2) % 3)) -eq 0 ] ||
	{ echo "usage: fig-mr-loops-hys.sh STATIC SPENCER RECORD T0 T1 [RECORD T0 T1 ...]" >&2; exit 2; }
static=$1 spencer=$2; shift 2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/erkit-loops.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
k=0
while [ $# -gt 0 ]; do
	r=$1 t0=$2 t1=$3; shift 3
	name=$(basename "$r" .csv); name=${name#sine-}
	erpredict -m "$static" <"$r" | pick 0 t x v f f_hat >"$tmp/s"
	erpredict -m "$spencer" <"$r" | pick 0 f_hat >"$tmp/p"
	paste -d, "$tmp/s" "$tmp/p" |
	awk -F, -v k=$k -v t0="$t0" -v t1="$t1" -v name="$name" '
		NR == 1 { if (k == 0) print "test,t,x,v,f,f_static,f_spencer"
			else printf "\n\n"; next }
		$1 + 0 >= t0 + 0 && $1 + 0 <= t1 + 0 { print name "," $0 }'
	k=$((k + 1))
done
