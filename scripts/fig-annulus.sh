#!/bin/sh
# The annulus and the Herschel-Bulkley fluid (PHYSICS.md section 7) for a
# typical MR valve: an annular gap h = 1 mm through which the fluid flows
# at a mean speed of 1 m/s (Q = 1.2e-4 m^3/s at ri 19 mm, ro 20 mm),
# tau_y 20 kPa, plastic viscosity 0.1 Pa s.
#   sh scripts/fig-annulus.sh ratio   the slit approximation's error
#       (dpdx_slit/dpdx - 1, h = ro - ri, b = pi (ri + ro)) over ri/ro =
#       0.5 .. 0.99 at that gap and speed: fixed walls (Bingham, and
#       Herschel-Bulkley n = 0.6 through the same stress at 6000 /s), and
#       the inner wall (a piston) sliding at 0.5 m/s with and against the
#       flow; columns case, ratio, dpdx, slit_err
#   sh scripts/fig-annulus.sh n       the Bingham idealisation's error
#       (the Bingham fluid through the flow curve at the wall shear rate,
#       dpdx_bingham/dpdx - 1) over n = 0.3 .. 1.5 in the 19/20 mm valve,
#       K = 0.1 (6000 /s)^(1 - n) Pa s^n (the same stress as the Bingham
#       fluid at the nominal rate 6 V/h), fixed walls and the piston at
#       0.5 m/s against the flow; columns case, n, K, dpdx, bingham_err
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=${ERKIT_BIN:-$top/bin}:$PATH
f=${TMPDIR:-/tmp}/fig-annulus.$$
trap 'rm -f "$f"' EXIT
A='--geometry annulus --tau_y 20000'
# pick CASE NAME...: CASE and the named columns of erflow's output
pick() {
	awk -F, -v k="$1" -v names="$2" 'NR == 1 { m = split(names, w, " ")
		for (i = 1; i <= NF; i++) c[$i] = i; next }
		{ s = k; for (j = 1; j <= m; j++) s = s "," $c[w[j]]; print s }'
}
case ${1:-ratio} in
ratio)
	awk 'BEGIN { print "ratio,ri,ro,Q"; h = 1e-3
		for (i = 0; i <= 60; i++) { k = 0.5 + 0.49 * i / 60; ro = h / (1 - k)
			printf "%.6g,%.17g,%.17g,%.17g\n", k, ro - h, ro,
			    3.141592653589793 * (ro * ro - (ro - h) ^ 2) } }' >"$f"
	echo "case,ratio,dpdx,slit_err"
	erflow $A --eta 0.1 <"$f" | pick bingham "ratio dpdx slit_err"
	erflow $A --fluid herschel-bulkley --K 3.2676 --n 0.6 <"$f" |
	    pick herschel-bulkley "ratio dpdx slit_err"
	erflow $A --eta 0.1 --U 0.5 <"$f" | pick piston-with "ratio dpdx slit_err"
	erflow $A --eta 0.1 --U -0.5 <"$f" | pick piston-against "ratio dpdx slit_err"
	;;
n)
	awk 'BEGIN { print "n,K"; for (i = 0; i <= 48; i++) { n = 0.3 + 1.2 * i / 48
		printf "%.6g,%.17g\n", n, 0.1 * 6000 ^ (1 - n) } }' >"$f"
	echo "case,n,K,dpdx,bingham_err"
	V='--fluid herschel-bulkley --ri 0.019 --ro 0.02 --Q 1.2e-4'
	erflow $A $V <"$f" | pick fixed "n K dpdx bingham_err"
	erflow $A $V --U -0.5 <"$f" | pick piston-against "n K dpdx bingham_err"
	;;
*)	echo "usage: fig-annulus.sh ratio|n" >&2; exit 2 ;;
esac
