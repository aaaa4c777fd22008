#!/bin/sh
# The identification metrics of the batch report (scripts/report.mk):
# what erident finds in the project's sample data, beside the values the
# data were made with (scripts/make-data.sh), and with --shared in the
# measured MR records of ../shared/data.  One CSV table on stdout:
# group, item, parameter, value, se, truth.
# Usage: sh scripts/ident-metrics.sh [--shared]
set -eu
. "$(dirname "$0")/figlib.sh"
echo "group,item,parameter,value,se,truth"
# The sample fluid's power law tau_y = alpha E^beta (6.9), yield as the
# mean stress over 0.0048-0.48 /s.
erident rheometer --yield mean --rate-min 0.0048 --rate-max 0.48 --power-law \
	-p 4 <"$DATA/flowcurves.csv" |
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ print "sample fluid (data/flowcurves.csv),power law,alpha (Pa),"  $c["alpha"] "," $c["se_alpha"] ",73.9"
	  print "sample fluid (data/flowcurves.csv),power law,beta," $c["beta"] "," $c["se_beta"] ",1.27" }'
# Duct-flow identification (appendix B.3): per method and noise, the
# windows with an estimate and the median relative errors.
for nf in "0%:duct-ramp.csv" "1%:duct-ramp-noisy.csv"; do
	for method in exact gavin; do
		erident duct --h 1e-3 --b 0.1 --method $method <"$DATA/${nf#*:}" |
		awk -F, -v item="${nf%%:*} noise / $method" -v src="${nf#*:}" '
			NR == FNR { if (/^#/) next
				if (!h++) { for (i = 1; i <= NF; i++) if ($i == "tau_y") t = i; next }
				tau[++n] = $t; next }
			FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
			{ w++ }
			$c["status"] == "ok" { a = $c["i_first"]; b = $c["i_last"]; s = 0
				for (i = a; i <= b; i++) s += tau[i]; s /= b - a + 1
				e = ($c["tau_y"] - s) / s; et[++k] = e < 0 ? -e : e
				e = ($c["eta"] - 0.5) / 0.5; ee[k] = e < 0 ? -e : e }
			function median(x, m,   i, j, y) { for (i = 1; i <= m; i++) y[i] = x[i]
				for (i = 2; i <= m; i++) for (j = i; j > 1 && y[j-1] > y[j]; j--) {
					t = y[j]; y[j] = y[j-1]; y[j-1] = t }
				return m % 2 ? y[(m + 1) / 2] : (y[m / 2] + y[m / 2 + 1]) / 2 }
			END { g = "duct flow (data/" src ")"
				printf "%s,%s,windows ok,%d of %d,,\n", g, item, k, w
				printf "%s,%s,median |error| of tau_y,%.3g,,0\n", g, item, median(et, k)
				printf "%s,%s,median |error| of eta,%.3g,,0\n", g, item, median(ee, k) }' \
			"$DATA/${nf#*:}" -
	done
done
[ "${1:-}" = --shared ] || exit 0
# The measured MR damper: Stanway's model f = fy sgn(v) + c v + f_offset
# per coil current, outside |v| = 0.02 m/s (erident device).
for f in "$SHARED"/mr-sine/sine-*.csv; do sed 1d "$f"; done |
erident device --names t,x,v,f,I --map E=I --deadband 0.02 -p 4 |
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ g = "MR damper (shared mr-sine)"; it = "I = " $c["E"] " A"
	  print g "," it ",fy (N)," $c["fy"] ",,"
	  print g "," it ",c (N s/m)," $c["c"] ",,"
	  print g "," it ",r2," $c["r2"] ",," }' | sort -t, -k2,2 -s
# The measured MR fluids: tau_y = alpha (field level)^beta per sample.
[ -f "$SHARED/mr-rheometer/flowcurves.csv" ] || exit 0
erident rheometer --map E=field --by sample --rate-min 0.1 --rate-max 100 \
	--power-law -p 4 <"$SHARED/mr-rheometer/flowcurves.csv" |
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ g = "MR fluids (shared mr-rheometer)"
	  print g "," $c["sample"] ",alpha (Pa/level^beta)," $c["alpha"] "," $c["se_alpha"] ","
	  print g "," $c["sample"] ",beta," $c["beta"] "," $c["se_beta"] "," }'
