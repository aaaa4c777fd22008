#!/bin/sh
# Figures B.9 and B.10 of Gavin 1994: yield stress and viscosity
# identified from duct-flow records, 20 records at a time (erident duct),
# against the values the records were simulated with.  The records are
# the project's data/duct-ramp.csv (exact pressures, "0%") and
# data/duct-ramp-noisy.csv (1% noise), h = 1 mm, b = 0.1 m; both methods:
# exact (least squares against the exact slit solution) and gavin (the
# dissertation's residual (B.36) with a simplex).  tau_true is the mean
# simulated tau_y over each window (the data's tau_y column).
# Writes noise, method, i_first, i_last, i_mid, tau_y, eta, se_tau_y,
# se_eta, status, tau_true; one gnuplot data set per noise and method.
# Usage: sh scripts/fig-B.9.sh [clean.csv noisy.csv] > table.csv
set -eu
. "$(dirname "$0")/figlib.sh"
clean=${1:-$DATA/duct-ramp.csv}
noisy=${2:-$DATA/duct-ramp-noisy.csv}
k=0
for nf in "0%:$clean" "1%:$noisy"; do
	noise=${nf%%:*} f=${nf#*:}
	for method in exact gavin; do
		[ $k -eq 0 ] || printf '\n\n'
		erident duct --h 1e-3 --b 0.1 --method $method <"$f" |
		awk -F, -v noise="$noise" -v method=$method -v k=$k '
			NR == FNR { if (/^#/) next
				if (!h++) { for (i = 1; i <= NF; i++) if ($i == "tau_y") c = i; next }
				tau[++n] = $c; next }
			FNR == 1 { for (i = 1; i <= NF; i++) d[$i] = i
				if (k == 0) print "noise,method,i_first,i_last,i_mid,tau_y,eta,se_tau_y,se_eta,status,tau_true"
				next }
			{ a = $d["i_first"]; b = $d["i_last"]; s = 0
			  for (i = a; i <= b; i++) s += tau[i]
			  printf "%s,%s,%s,%s,%g,%s,%s,%s,%s,%s,%.6g\n", noise, method, a, b,
				(a + b) / 2, $d["tau_y"], $d["eta"], $d["se_tau_y"], $d["se_eta"],
				$d["status"], s / (b - a + 1) }' "$f" -
		k=$((k + 1))
	done
done
