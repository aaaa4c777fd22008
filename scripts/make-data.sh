#!/bin/sh
# Regenerate the sample records in data/ exactly (no randomness here).
# Usage: sh scripts/make-data.sh [DIR]
set -eu
dir=${1:-$(cd "$(dirname "$0")/.." && pwd)/data}
LC_ALL=C
export LC_ALL

# Figure 3.5 of the dissertation: gaps of 1 to 5 mm for three flow rates,
# tau_y = 1 kPa, eta = 0.1 Pa s, b = 0.1 m, fixed walls.
awk 'BEGIN {
	print "# Gap sweep of Gavin (1994) Figure 3.5: P against h for three flows."
	print "# Units: Q m^3/s, h mm (read with --unit h=mm)."
	print "Q,h"
	split("1e-6 1e-5 1e-4", q, " ")
	for (k = 1; k <= 3; k++) {
		for (i = 0; i <= 40; i++)
			printf "%s,%.1f\n", q[k], 1 + i * 0.1
		if (k < 3) print ""
	}
}' >"$dir/gap-sweep.csv"
