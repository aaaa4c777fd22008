#!/bin/sh
# Figures 6.29, 6.30 and 6.32-6.35 of Gavin 1994: a Chebyshev model
# applied to a test record: the record's columns, the predicted force
# f_hat and the residual f_res = f - f_hat (erpredict), optionally only
# the records with T0 <= t <= T1, every N-th of them (to keep long
# records plottable; the error summaries in the report use all records).
# Usage: sh scripts/fig-6.32.sh MODEL RECORD [T0 T1 [N]] > table.csv
#   e.g. erfit --vars x,v --degree 11,11 --method shepard --nodes 50,50 \
#            < data/large-E3.2-sine.csv > large-E3.2.model
#        sh scripts/fig-6.32.sh large-E3.2.model data/large-E3.2-random.csv
set -eu
. "$(dirname "$0")/figlib.sh"
[ $# -ge 2 ] || { echo "usage: fig-6.32.sh MODEL RECORD [T0 T1 [N]]" >&2; exit 2; }
erpredict -m "$1" <"$2" |
awk -F, -v t0="${3:--inf}" -v t1="${4:-inf}" -v every="${5:-1}" '
	BEGIN { t0 = t0 == "-inf" ? -1e300 : t0 + 0; t1 = t1 == "inf" ? 1e300 : t1 + 0 }
	/^#/ { next }
	!n++ { for (i = 1; i <= NF; i++) if ($i == "t") c = i; print; next }
	$c + 0 >= t0 && $c + 0 <= t1 && k++ % every == 0'
