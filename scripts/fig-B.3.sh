#!/bin/sh
# Figures B.3, B.4 and 6.1 of Gavin 1994: the dimensionless pressure
# gradient P(T, V) of a slit with one sliding wall, exact (the quintic,
# 3.16) and by the approximation (B.34), its error, and the wall-stress
# term V/(6A) of (6.7), for T = 0.01, 0.1, 1, 10, 100, 1000 and
# V = 0 to 0.5 (the damper range).  One gnuplot data set per T.
# Usage: sh scripts/fig-B.3.sh > table.csv     (columns T, V, P, A, type,
# P_approx, approx_err, V_6A; drawn by fig-B.3.gp, fig-B.4.gp, fig-6.1.gp)
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=${ERKIT_BIN:-$top/bin}:$PATH
awk 'BEGIN { print "T,V"
	split("0.01 0.1 1 10 100 1000", T, " ")
	for (k = 1; k <= 6; k++) {
		if (k > 1) printf "\n\n"
		for (j = 0; j <= 200; j++) printf "%s,%g\n", T[k], j * 0.0025
	}
}' |
erflow --dimensionless |
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; print $0 ",V_6A"; next }
	$0 == "" { print; next }
	{ print $0 "," $c["V"] / (6 * $c["A"]) }'
