#!/bin/sh
# Draw one figure: run a gnuplot script of scripts/ on the tables in DIR
# and write OUT, a PNG (pngcairo, or gnuplot's png terminal where cairo is
# missing) or an SVG, chosen by OUT's suffix.  The gnuplot scripts set no
# terminal of their own; they read their tables as data.'/NAME.csv'.
# Usage: sh scripts/plot.sh SCRIPT.gp DIR OUT.png|OUT.svg
set -eu
[ $# -eq 3 ] || { echo "usage: plot.sh SCRIPT.gp DIR OUT.png|OUT.svg" >&2; exit 2; }
gp=$1 dir=$2 out=$3
GNUPLOT=${GNUPLOT:-gnuplot}
font="${ERKIT_FONT:-Sans},11"
case $out in
*.png)
	if "$GNUPLOT" -e 'set terminal pngcairo' >/dev/null 2>&1; then
		term="pngcairo enhanced size 960,640 font '$font' linewidth 1.5"
	else
		term="png enhanced size 960,640"
	fi ;;
*.svg)	term="svg enhanced size 960,640 dynamic font '$font' linewidth 1.5" ;;
*)	echo "plot.sh: $out: not .png or .svg" >&2; exit 2 ;;
esac
tmp=$out.tmp
trap 'rm -f "$tmp"' EXIT INT TERM
LC_ALL=C "$GNUPLOT" -e "set terminal $term; set output '$tmp'; data = '$dir'" \
	"$(dirname "$0")/style.gp" "$gp"
mv "$tmp" "$out"
