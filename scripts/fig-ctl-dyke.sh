#!/bin/sh
# The Dyke et al. (1996) model under El Centro NS played 5 times faster
# (CONTROL.md section 4): one law's response, every 2nd record: time,
# floor displacements, the damper's drift velocity (v1), force and
# lagged voltage.  A law column tells the laws apart.
# Usage: sh scripts/fig-ctl-dyke.sh RECORD LAW... > table.csv
#   e.g. sh scripts/fig-ctl-dyke.sh \
#            ../shared/data/ground-motion/elcentro-1940-ns-0.01s.csv none on
set -eu
. "$(dirname "$0")/figlib.sh"
[ $# -ge 2 ] || { echo "usage: fig-ctl-dyke.sh RECORD LAW..." >&2; exit 2; }
r=$1; shift
echo "law,t,x1,x2,x3,v1,f1,u1"
for law; do
	ercontrol --preset dyke1996 --time-scale 0.2 --control "$law" <"$r" |
	awk -F, -v law="$law" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
		NR % 2 == 0 { printf "%s,%s,%s,%s,%s,%s,%s,%s\n", law, $c["t"] * 0.2,
		    $c["x1"], $c["x2"], $c["x3"], $c["v1"],
		    ("f1" in c) ? $c["f1"] : "", ("u1" in c) ? $c["u1"] : "" }'
done
