#!/bin/sh
# Figure 3.5 of Gavin 1994: the dynamic range P against the gap h = 1 to
# 5 mm for Q = 1e-6, 1e-5, 1e-4 m^3/s, tau_y = 1 kPa, eta = 0.1 Pa s,
# b = 0.1 m, from the project's sample data/gap-sweep.csv (h in mm).
# Usage: sh scripts/fig-3.5.sh [gap-sweep.csv] > table.csv
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=${ERKIT_BIN:-$top/bin}:$PATH
erflow --b 0.1 --tau_y 1000 --eta 0.1 --unit h=mm <"${1:-$top/data/gap-sweep.csv}"
