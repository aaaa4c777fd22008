#!/bin/sh
# The dissertation's question (ercontrol(1), EXAMPLES): the large ER
# damper in a 10 t, 1 Hz, 2 % SDOF under El Centro (0.02 s record, first
# 15 s): peak drift and absolute acceleration against the constant field
# (kind sweep), and under each semi-active law (kind law; cmd empty).
# Usage: sh scripts/fig-ctl-er.sh RECORD > table.csv
set -eu
. "$(dirname "$0")/figlib.sh"
[ $# -eq 1 ] || { echo "usage: fig-ctl-er.sh RECORD" >&2; exit 2; }
tmp=$(mktemp "${TMPDIR:-/tmp}/erkit-ctl.XXXXXX")
trap 'rm -f "$tmp"' EXIT INT TERM
awk -F, 'NR == 1 || $1 <= 15' "$1" >"$tmp"
D="--mass 10000 --stiffness 394784 --zeta 0.02"
E="--damper story=1,bingham,plates=9,thick=4.76e-3,l=0.356,b=0.254,hi=0.78e-3,ho=1.17e-3,eta=0.01,alpha=15.5,beta=1.86,vmax=3.2,lag=1000"
echo "kind,name,cmd,d1,a1"
for i in 0 1 2 3 4 5 6 7 8; do
	v=$(echo $i | awk '{ print $1 * 0.4 }')
	ercontrol $D $E --control constant=$v --summary <"$tmp" |
	awk -F, -v v=$v '{ x[$1] = $2 } END { print "sweep,constant," v "," x["d1"] "," x["a1"] }'
done
for law in bang-bang lyapunov max-energy mhf "skyhook --c-sky 20000" \
    "clipped-optimal --lqr-acc 1 --lqr-r 1e-8"; do
	ercontrol $D $E --control $law --summary <"$tmp" |
	awk -F, -v l="${law%% *}" '{ x[$1] = $2 } END { print "law," l ",," x["d1"] "," x["a1"] }'
done
