#!/bin/sh
# The measured MR damper under the earthquake-like motion (mr-quake)
# against three models fitted to its sinusoidal tests (mr-sine): the
# static Chebyshev model of f(x, v, I) (erfit), Spencer's modified
# Bouc-Wen model and the Bouc-Wen model (erident hysteresis), each
# applied to the records by erpredict (the hysteretic state integrated
# along each record from its start).  Two tables:
#   fig-mr-quake-hys.sh STATIC SPENCER BOUCWEN T0 T1 N RECORD...
#	t, I, f, f_static, f_spencer, f_bouc_wen: the records with
#	T0 <= t <= T1, every N-th of them, one gnuplot data set per RECORD;
#   fig-mr-quake-hys.sh -e STATIC SPENCER BOUCWEN RECORD...
#	model, I, n, rmse, e, max_abs: each model's errors (6.12) over all
#	the RECORDs joined (I = all), then at each current (--summary-by I).
# Usage: sh scripts/fig-mr-quake-hys.sh [-e] STATIC SPENCER BOUCWEN ... > table.csv
#   e.g. erident hysteresis --control I -o spencer.model < sine.csv
set -eu
. "$(dirname "$0")/figlib.sh"
usage() { echo "usage: fig-mr-quake-hys.sh STATIC SPENCER BOUCWEN T0 T1 N RECORD..." >&2
	echo "       fig-mr-quake-hys.sh -e STATIC SPENCER BOUCWEN RECORD..." >&2; exit 2; }
errors=no
[ "${1:-}" = -e ] && { errors=yes; shift; }
[ $# -ge 3 ] || usage
static=$1 spencer=$2 boucwen=$3; shift 3

if [ $errors = yes ]; then
	[ $# -ge 1 ] || usage
	tmp=$(mktemp "${TMPDIR:-/tmp}/erkit-quake.XXXXXX")
	trap 'rm -f "$tmp"' EXIT INT TERM
	# the records end to end under the first header: t goes back at
	# each join, so erpredict starts the state and the velocity anew
	awk 'FNR == 1 { h = 0; files++ } /^#/ { next } !h++ && files > 1 { next } { print }' \
		"$@" >"$tmp"
	echo model,I,n,rmse,e,max_abs
	for m in static:"$static" spencer:"$spencer" bouc-wen:"$boucwen"; do
		name=${m%%:*} file=${m#*:}
		erpredict -m "$file" --summary <"$tmp" | pick 0 n rmse e max_abs |
			sed "1d; s/^/$name,all,/"
		erpredict -m "$file" --summary-by I <"$tmp" | pick 0 I n rmse e max_abs |
			sed "1d; s/^/$name,/"
	done
	exit 0
fi

[ $# -ge 4 ] || usage
t0=$1 t1=$2 every=$3; shift 3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/erkit-quake.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
k=0
for r; do
	erpredict -m "$static" <"$r" | pick 0 t I f f_hat >"$tmp/s"
	erpredict -m "$spencer" <"$r" | pick 0 f_hat >"$tmp/p"
	erpredict -m "$boucwen" <"$r" | pick 0 f_hat >"$tmp/b"
	paste -d, "$tmp/s" "$tmp/p" "$tmp/b" |
	awk -F, -v k=$k -v t0="$t0" -v t1="$t1" -v every="$every" '
		NR == 1 { if (k == 0) print "t,I,f,f_static,f_spencer,f_bouc_wen"
			else printf "\n\n"; next }
		$1 + 0 >= t0 + 0 && $1 + 0 <= t1 + 0 && n++ % every == 0'
	k=$((k + 1))
done
