#!/bin/sh
# Figure 6.25 of Gavin 1994: equivalent viscous damping c_eq = WD T/(2 pi^2
# A^2) (6.11) against the amplitude of motion, per field, for the large
# damper's sinusoidal records of growing amplitude (default the project's
# data/large-E*-sine.csv): erdamp --loops on the recorded force ("data")
# and on the Bingham model's force at the same motion ("model").
# Writes E, source, cycle, amp, c_eq, wd; one gnuplot data set per record.
# Usage: sh scripts/fig-6.25.sh [record.csv ...] > table.csv
set -eu
. "$(dirname "$0")/figlib.sh"
[ $# -gt 0 ] || set -- "$DATA"/large-E*-sine.csv
k=0
for f; do
	E=$(awk -F, '/^#/ { next } !n++ { for (i = 1; i <= NF; i++) if ($i == "E") c = i; next }
		{ print $c; exit }' "$f")
	{ erdamp --loops <"$f" 2>/dev/null | sed "1s/^/E,source,/; 1!s/^/$E,data,/"
	  erdamp $LARGE <"$f" | erdamp --loops --force f_model 2>/dev/null |
		sed "1d; s/^/$E,model,/"; } | pick $k E source cycle amp c_eq wd
	k=$((k + 1))
done
