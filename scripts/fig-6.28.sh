#!/bin/sh
# Figure 6.28 of Gavin 1994: the fitted Chebyshev surface f(x, v) of a
# model file written by erfit, on a 41 by 41 grid over the model's bounds
# (erpredict --grid; one gnuplot block per x for splot).
# Usage: sh scripts/fig-6.28.sh MODEL > table.csv
#   e.g. erfit --vars x,v --degree 11,11 --method shepard --nodes 50,50 \
#            < data/large-E3.2-sine.csv > large-E3.2.model
set -eu
. "$(dirname "$0")/figlib.sh"
[ $# -eq 1 ] || { echo "usage: fig-6.28.sh MODEL" >&2; exit 2; }
erpredict -m "$1" --grid 41x41
