#!/bin/sh
# Figures 6.22 and 6.26 of Gavin 1994: force-velocity and force-
# displacement loops of the large damper, test record against the Bingham
# model.  For each sinusoidal test record (t, x, v, E, f; default the
# project's data/large-E*-sine.csv) erdamp appends the force of the exact
# Bingham model (6.8), f_model, at the record's own motion and field.
# Writes t, x, v, E, f, f_model, one gnuplot data set per record.
# Usage: sh scripts/fig-6.22.sh [record.csv ...] > table.csv
set -eu
. "$(dirname "$0")/figlib.sh"
[ $# -gt 0 ] || set -- "$DATA"/large-E*-sine.csv
k=0
for f; do
	erdamp $LARGE <"$f" | pick $k t x v E f f_model
	k=$((k + 1))
done
