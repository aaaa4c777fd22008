#!/bin/sh
# Figure 3.8 of Gavin 1994: the trade-off between dynamic range and
# response time.  For gaps h = 0.5 to 5 mm and flows Q = 1e-6, 1e-5,
# 1e-4 m^3/s (tau_y = 1 kPa, eta = 0.1 Pa s, rho = 100 kg/m^3, b = 0.1 m,
# PHYSICS.md section 4), ertransient appends the time scale t_hat = rho
# h^2/eta and t_0.99 (field-off series, n = 50), erflow the dynamic range
# P; the joined table Q, h, t_hat, t_0.99, P goes to stdout, one block per
# flow rate (two blank lines between, gnuplot's "index"; both programs
# pass blank lines through in place).  With a PNG or SVG name, and gnuplot
# installed, it also draws P against t_hat there (scripts/fig-3.8.gp).
# Usage: sh scripts/fig-3.8.sh [PNG|SVG] > table.csv
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=${ERKIT_BIN:-$top/bin}:$PATH
out=${1:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fig-3.8.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

awk 'BEGIN {
	print "Q,h"
	split("1e-6 1e-5 1e-4", q, " ")
	for (i = 1; i <= 3; i++) {
		if (i > 1)
			printf "\n\n"
		for (j = 0; j <= 18; j++)
			printf "%s,%.6g\n", q[i], (0.5 + 0.25 * j) * 1e-3
	}
}' |
ertransient --b 0.1 --eta 0.1 --rho 100 --fractions 0.99 |
erflow --b 0.1 --eta 0.1 --tau_y 1000 |
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
	print "Q,h,t_hat,t_0.99,P"; next }
	$0 == "" { print; next }
	{ print $c["Q"] "," $c["h"] "," $c["t_hat"] "," $c["t_0.99"] "," $c["P"] }' |
tee "$tmp/fig-3.8.csv"

if [ -n "$out" ]; then
	if command -v "${GNUPLOT:-gnuplot}" >/dev/null 2>&1; then
		sh "$top/scripts/plot.sh" "$top/scripts/fig-3.8.gp" "$tmp" "$out" &&
			echo "fig-3.8: wrote $out" >&2
	else
		echo "fig-3.8: gnuplot not found; no $out" >&2
	fi
fi
