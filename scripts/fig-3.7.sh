#!/bin/sh
# Figure 3.7 of Gavin 1994: the Bingham-to-Newtonian transient after the
# field is switched off, velocity profiles across the gap at t/t_hat = 0,
# 0.001, 0.003, 0.01, 0.03, 0.1, 0.3 and 1, from the blunt start profile
# (3.28) with n = 50 (ertransient's default), by the series (3.36)-(3.41).
# Written dimensionless: y/h and u/U0 = u b h/Q (h = 1 mm, U0 = 1 m/s;
# the shapes do not depend on them), one gnuplot data set per time
# (ertransient's rows start with the record's own field h).
# Usage: sh scripts/fig-3.7.sh > table.csv
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=${ERKIT_BIN:-$top/bin}:$PATH
printf 'h\n1e-3\n' |
ertransient --profile 0,0.001,0.003,0.01,0.03,0.1,0.3,1 --points 100 \
	--U0 1 --eta 0.1 --rho 1000 |
awk -F, 'NR == 1 { print "t_rel,y_h,u_U0"; next }
	$0 == "" { printf "\n\n"; next }
	{ printf "%s,%.6g,%.6g\n", $3, $4 / 1e-3, $5 }'
