#!/bin/sh
# Write the batch report's index: R/index.md (Markdown) and R/index.html
# (one self-contained page: the PNGs embedded as base64 data: URIs), each
# figure with the one-line caption of its gnuplot script ("# caption:"),
# its SVG and its table, then the tables of metrics.
# Usage: sh scripts/report-index.sh R [--no-figures] FIG...
set -eu
S=$(cd "$(dirname "$0")" && pwd)
R=$1; shift
figures=yes
[ "${1:-}" = --no-figures ] && { figures=no; shift; }
LC_ALL=C
export LC_ALL

caption() { sed -n 's/^# caption: //p' "$S/$1.gp" | head -1; }
# the tables a figure's script reads, from its data.'/NAME.csv' strings
tables() { grep -o "data\.'/[^']*\.csv'" "$S/$1.gp" | sed "s|data\.'/||; s|'\$||" | sort -u; }
esc() { sed 's/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g'; }
# csv2md FILE, csv2html FILE: a CSV table without quoted fields
csv2md() { awk -F, 'NR == 1 { s = "|"; t = "|"; for (i = 1; i <= NF; i++) { s = s " " $i " |"; t = t " --- |" }
	print s; print t; next } { s = "|"; for (i = 1; i <= NF; i++) s = s " " $i " |"; print s }' "$1"; }
csv2html() { esc <"$1" | awk -F, 'BEGIN { print "<table>" }
	{ c = NR == 1 ? "th" : "td"; s = "<tr>"; for (i = 1; i <= NF; i++) s = s "<" c ">" $i "</" c ">"
	  print s "</tr>" } END { print "</table>" }'; }
# links FIG SVG TABLE: after a caption, the figure's SVG (printf format
# SVG of the figure's name) and its tables (TABLE of each name, twice)
links() {
	[ $figures = yes ] && printf "$2" "$1"
	printf ' Table:'
	for t in $(tables "$1"); do printf "$3" "$t" "$t"; done
}

md=$R/index.md.tmp html=$R/index.html.tmp
trap 'rm -f "$md" "$html"' EXIT INT TERM
stamp="erkit $(sed -n 's/^VERSION *= *//p' "$S/../Makefile" 2>/dev/null | head -1)"
{
	echo "# erkit batch report"
	echo
	echo "Made by \`make report\` ($stamp) from the sample records in data/"
	echo "(scripts/make-data.sh) and, where present, the measured MR records in"
	echo "../shared/data.  Every number comes from an erkit pipeline: the tables are in"
	echo "data/, the models in models/."
	[ $figures = yes ] || { echo; echo "gnuplot was not found: there are no figures, only the tables."; }
	echo
	echo "## Figures"
	echo
	for f; do
		echo "### $f"
		echo
		[ $figures = yes ] && echo "![$f]($f.png)" && echo
		printf '%s' "$(caption "$f")"
		links "$f" ' [SVG](%s.svg).' ' [%s](data/%s)'
		printf '\n\n'
	done
	echo "## Model errors"
	echo
	echo "e is the relative RMS error (6.12), sqrt(sum (f - f_hat)^2 / sum f^2); rmse and max_abs in N."
	echo
	csv2md "$R/metrics-models.csv"
	echo
	echo "## Identified parameters"
	echo
	csv2md "$R/metrics-ident.csv"
} >"$md"
{
	cat <<'HEAD'
<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>erkit batch report</title>
<style>
body { font-family: sans-serif; max-width: 1000px; margin: 2em auto; padding: 0 1em; color: #222; }
figure { margin: 2em 0; } img { max-width: 100%; border: 1px solid #ddd; }
figcaption { margin-top: .4em; } table { border-collapse: collapse; font-size: 90%; margin: 1em 0; }
td, th { border: 1px solid #ccc; padding: .2em .5em; text-align: left; } th { background: #f0f0f0; }
code { background: #f4f4f4; }
</style></head><body>
<h1>erkit batch report</h1>
HEAD
	echo "<p>Made by <code>make report</code> ($stamp) from the sample records in data/ (scripts/make-data.sh) and, where present, the measured MR records in ../shared/data. Every number comes from an erkit pipeline; the tables are in data/, the models in models/.</p>"
	[ $figures = yes ] || echo "<p><strong>gnuplot was not found: there are no figures, only the tables.</strong></p>"
	echo "<h2>Figures</h2>"
	for f; do
		echo "<figure id=\"$f\">"
		if [ $figures = yes ]; then
			printf '<img alt="%s" src="data:image/png;base64,' "$f"
			base64 <"$R/$f.png" | tr -d '\n'
			echo '">'
		fi
		printf '<figcaption><strong>%s.</strong> %s' "$f" "$(caption "$f" | esc)"
		links "$f" ' <a href="%s.svg">SVG</a>.' ' <a href="data/%s">%s</a>'
		echo "</figcaption></figure>"
	done
	echo "<h2>Model errors</h2>"
	echo "<p>e is the relative RMS error (6.12), sqrt(&Sigma;(f &minus; f&#770;)&sup2; / &Sigma;f&sup2;); rmse and max_abs in N.</p>"
	csv2html "$R/metrics-models.csv"
	echo "<h2>Identified parameters</h2>"
	csv2html "$R/metrics-ident.csv"
	echo "</body></html>"
} >"$html"
mv "$md" "$R/index.md"
mv "$html" "$R/index.html"
echo "report: wrote $R/index.md and $R/index.html ($# figures$([ $figures = yes ] || echo ", not drawn"))"
