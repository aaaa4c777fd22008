#!/bin/sh
# Peak responses of the Dyke et al. (1996) model per law, erkit's beside
# the paper's Table 2: one row per law and floor (k numbers the laws for
# the bars), x in cm and a in cm/s^2.
# Usage: sh scripts/fig-ctl-peaks.sh RECORD > table.csv
set -eu
. "$(dirname "$0")/figlib.sh"
[ $# -eq 1 ] || { echo "usage: fig-ctl-peaks.sh RECORD" >&2; exit 2; }
echo "law,k,floor,x,x_pub,a,a_pub"
k=0
for law in none off on clipped-optimal; do
	k=$((k + 1))
	ercontrol --preset dyke1996 --time-scale 0.2 --control $law --summary <"$1" |
	awk -F, -v law=$law -v k=$k 'BEGIN {
		p["none"] = "0.538 0.820 0.962 856 1030 1400"
		p["off"] = "0.211 0.357 0.455 420 480 717"
		p["on"] = "0.076 0.196 0.306 281 494 767"
		p["clipped-optimal"] = "0.114 0.185 0.212 696 739 703"
		split(p[law], q, " ") }
		{ v[$1] = $2 }
		END { for (i = 1; i <= 3; i++)
			printf "%s,%d,%d,%.4g,%s,%.4g,%s\n", law, k, i,
			    v["x" i] * 100, q[i], v["a" i] * 100, q[3 + i] }'
done
