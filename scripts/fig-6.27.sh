#!/bin/sh
# Figure 6.27 of Gavin 1994: how the error e (6.12) of the Chebyshev
# curve-fit falls with the degree and the number of interpolation points,
# for the dissertation's method (erfit --method shepard, inverse-distance
# interpolation onto the grid of Chebyshev zeros, power 8), degree
# 5, 7, 9, 11, 15 in both x and v, 16 to 50 points in each, from 5-fold
# cross-validation in blocks of 100 records (erfit --cv) on a sinusoidal
# test record (default data/large-E3.2-sine.csv).
# Writes nodes, deg_x, deg_v, e_train, e_cv.
# Usage: sh scripts/fig-6.27.sh [record.csv] > table.csv
set -eu
. "$(dirname "$0")/figlib.sh"
rec=${1:-$DATA/large-E3.2-sine.csv}
echo "nodes,deg_x,deg_v,e_train,e_cv"
for n in 16 20 25 30 35 40 45 50; do
	erfit --vars x,v --method shepard --nodes $n,$n --cv 5 --cv-block 100 \
		--degree 5,5 --degree 7,7 --degree 9,9 --degree 11,11 --degree 15,15 <"$rec" |
	awk -F, -v n=$n 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
		{ print n "," $c["deg_x"] "," $c["deg_v"] "," $c["e_train"] "," $c["e_cv"] }'
done |
# one block per degree, so that gnuplot draws a line through each
sort -t, -k2,2n -k1,1n | awk -F, 'NR > 1 && $2 != d { print "" } { d = $2; print }'
