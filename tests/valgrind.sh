#!/bin/sh
# valgrind memcheck over one representative run of each program (good
# records, a bad one kept going, comments; a model fitted and applied), on
# the normal build: no invalid access, no use of uninitialised values, no
# definite or indirect leak.  Skipped (with a note) without valgrind.
# Usage: sh tests/valgrind.sh BUILDDIR
set -u
B=${1:?usage: valgrind.sh BUILDDIR}
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
test_builddir
if ! command -v valgrind >/dev/null 2>&1; then
	echo "valgrind: not installed, skipped"
	exit 0
fi
test_tmp valgrind
fails=0 runs=0

vg() {	# name input command...: the run must be memcheck-clean
	name=$1 in=$2
	shift 2
	runs=$((runs + 1))
	valgrind -q --error-exitcode=99 --leak-check=full \
	    --errors-for-leak-kinds=definite,indirect \
	    --show-leak-kinds=definite,indirect --log-file="$tmp/vg.log" \
	    "$@" <"$in" >"$tmp/out" 2>"$tmp/err"
	st=$?
	if [ $st = 99 ] || [ -s "$tmp/vg.log" ] || [ $st -gt 2 ]; then
		echo "FAIL valgrind $name (status $st):"
		head -40 "$tmp/vg.log"
		fails=$((fails + 1))
	fi
}

printf '# gaps\nQ,h,tau_y,U\n1e-5,1e-3,0,0\n1e-5,1e-3,1000,0.05\n\n1e-5,x,1,0\n-2e-5,2e-3,500,-0.1\n' >"$tmp/flow"
vg erflow "$tmp/flow" "$B/bin/erflow" -k --b 0.1 --eta 0.1
awk 'BEGIN { pi = atan2(0, -1); print "t,x,plates,E"
	for (i = 0; i < 200; i++) { t = i / 50
		print t "," 0.01 * sin(2 * pi * t) ",3," (i % 50 < 25 ? 2 : 0) }
	print "4,x,3,0" }' >"$tmp/damp"
vg erdamp "$tmp/damp" "$B/bin/erdamp" -k --thick 4.76e-3 --l 0.356 \
    --b 0.254 --hi 0.78e-3 --eta 0.01 --alpha 73.9 --beta 1.27
printf 't,Q,tau_y\n0,1e-5,0\n0.01,1e-5,1000\n0.02,2e-5,0\n0.01,1,1\n' >"$tmp/hist"
vg ertransient "$tmp/hist" "$B/bin/ertransient" -k --solve --h 1e-3 \
    --b 0.1 --eta 0.1 --rho 1000 --grid 32
awk 'BEGIN { srand(3); print "x,v,E,f"
	for (i = 0; i < 120; i++) { x = 2 * rand() - 1; v = 2 * rand() - 1
		E = 2 * rand(); print x "," v "," E "," 100 * v + 50 * E * (v > 0 ? 1 : -1) + 10 * x }
	print "1,x,0,0" }' >"$tmp/fit"
vg erfit "$tmp/fit" "$B/bin/erfit" -k --vars x,v,E --degree 2,2,1 -o "$tmp/m"
[ -s "$tmp/m" ] || { echo "FAIL valgrind erfit: no model"; fails=$((fails + 1)); }
vg erpredict "$tmp/fit" "$B/bin/erpredict" -k -m "$tmp/m"
awk 'BEGIN { print "sample,E,rate,stress"
	for (k = 0; k <= 4; k++) for (j = 0; j <= 10; j++)
		print "a," k / 2 "," 0.1 * 10 ^ (j / 5) "," 73.9 * (k / 2) ^ 1.27 + 0.2 * 0.1 * 10 ^ (j / 5)
	print "a,1,x,1" }' >"$tmp/rheo"
vg erident "$tmp/rheo" "$B/bin/erident" rheometer -k --by sample
awk 'BEGIN { print "t,ag"; for (i = 0; i < 100; i++) print i / 500 "," sin(i / 5)
	print "0.2,x" }' >"$tmp/quake"
vg ercontrol "$tmp/quake" "$B/bin/ercontrol" -k --preset dyke1996 \
    --control clipped-optimal --summary --reference off
echo "valgrind ($(basename "$B")): $runs runs, $fails failed"
[ $fails -eq 0 ]
