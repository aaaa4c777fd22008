#!/bin/sh
# Figure 6.2 of Gavin 1994: the small device's fluid, (a) shear stress
# against shear rate at fields 0 to 4 kV/mm, (b) the yield stress against
# the field with the power law tau_y = alpha E^beta (6.9).  The yield
# stress is the mean stress over 0.0048-0.48 /s (the dissertation's
# definition; erident rheometer --yield mean), the power law is fitted by
# erident rheometer --power-law.  Input: flow curves with columns E, rate,
# stress (default the project's data/flowcurves.csv).
# Writes kind, E, rate, stress, tau_y, tau_law, alpha, beta: kind "curve"
# rows hold the flow curves, kind "yield" rows the identified tau_y and
# the power law at that E; one gnuplot data set per field for the curves.
# Usage: sh scripts/fig-6.2.sh [flowcurves.csv] > table.csv
set -eu
. "$(dirname "$0")/figlib.sh"
f=${1:-$DATA/flowcurves.csv}
opts='--yield mean --rate-min 0.0048 --rate-max 0.48'
law=$(erident rheometer $opts --power-law <"$f" | awk -F, 'NR == 1 {
	for (i = 1; i <= NF; i++) c[$i] = i; next } { print $c["alpha"] "," $c["beta"] }')
echo "kind,E,rate,stress,tau_y,tau_law,alpha,beta"
awk -F, '/^#/ { next } !n++ { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ if (n > 2 && $c["E"] != last) printf "\n\n"; last = $c["E"]
	  print "curve," $c["E"] "," $c["rate"] "," $c["stress"] ",,,," }' "$f"
printf '\n\n'
erident rheometer $opts <"$f" |
awk -F, -v law="$law" 'BEGIN { split(law, p, ",") }
	NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ E = $c["E"]; printf "yield,%s,,,%s,%.6g,%s,%s\n", E, $c["tau_y"],
		(E > 0 ? p[1] * exp(p[2] * log(E)) : 0), p[1], p[2] }'
