#!/bin/sh
# make demo: the main job on the project's own sample data.  The dynamic
# range P of a slit (Figure 3.5 of Gavin 1994) over gaps of 1 to 5 mm for
# three flow rates, tau_y = 1 kPa, eta = 0.1 Pa s, b = 0.1 m.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
out=${DEMO_OUT:-$top/demo-out}
mkdir -p "$out"
"$top/bin/erflow" --b 0.1 --tau_y 1000 --eta 0.1 --unit h=mm \
	<"$top/data/gap-sweep.csv" >"$out/gap-sweep.csv"
echo "wrote $out/gap-sweep.csv ($(grep -c '^[0-9]' "$out/gap-sweep.csv") records); P at h = 1, 3, 5 mm:"
awk -F, '/^[0-9]/ && ($2 == "1.0" || $2 == "3.0" || $2 == "5.0") {
	printf "  Q = %-6s m^3/s  h = %s mm  P = %-10.4g type %s\n", $1, $2, $4, $8 }' \
	"$out/gap-sweep.csv"
if command -v gnuplot >/dev/null; then
	gnuplot -e "set terminal pngcairo size 800,560; set output '$out/gap-sweep.png';
		set datafile separator ','; set logscale y; set grid;
		set xlabel 'gap h (mm)'; set ylabel 'dynamic range P';
		set title 'Figure 3.5: P against h, tau_y = 1 kPa, eta = 0.1 Pa s, b = 0.1 m';
		plot '$out/gap-sweep.csv' using 'h':'P' with lines title 'Q = 1e-6, 1e-5, 1e-4 m^3/s'" \
		2>/dev/null && echo "wrote $out/gap-sweep.png"
fi
