#!/bin/sh
# Figures 3.3 and 3.4 of Gavin 1994: the exact dynamic range P(T) of a slit
# with fixed walls (the cubic, 3.20), the design approximation (3.21) and
# its relative error, for T = 0.01 to 1000 (20 points per decade).
# Usage: sh scripts/fig-3.3.sh > table.csv     (columns T, P, A, type,
# P_approx, approx_err; drawn by fig-3.3.gp and fig-3.4.gp)
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=${ERKIT_BIN:-$top/bin}:$PATH
awk 'BEGIN { print "T"; for (i = -40; i <= 60; i++) printf "%.6g\n", 10 ^ (i / 20) }' |
erflow --dimensionless
