#!/bin/sh
# --help against the man page, both ways: every option that a program's
# --help names (erident: also each mode's --help) is named in its page's
# SYNOPSIS or OPTIONS, and every option the page's OPTIONS section lists
# (a .TP tag) is in its --help.  A program with modes lists them in
# modes() below, so that each mode's --help is read too.
# Usage: sh tests/man-options.sh B [program ...]
set -u
B=${1:?usage: man-options.sh BUILDDIR [program ...]}
shift
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
test_builddir
test_tmp manopt
# by default every program with a page in man/ (a new page is checked
# as soon as it is there)
if [ $# -eq 0 ]; then
	for page in "$top"/man/*.1; do
		set -- "$@" "$(basename "$page" .1)"
	done
fi

# the options named in text on stdin, one a line, sorted; "--NAME value"
# (roff: .BI \-\- NAME, or \-\-\fIname) stands for the quantity options
opts() {
	sed 's/\\-\\- \([A-Za-z]\)/--\1/g; s/\\-/-/g; s/\\f[BIRP]//g; s/\\(aq//g' |
	    grep -o -- '\(^\|[^a-zA-Z0-9_-]\)--*[a-zA-Z][a-zA-Z0-9_-]*' |
	    sed 's/^[^-]*//; s/-*$//' | grep -v '^-[a-zA-Z][a-zA-Z0-9_]' |
	    grep -- '^-' | sed 's/^--name$/--NAME/' | sort -u
}
modes() {
	case $1 in
	erident) echo duct rheometer device hysteresis ;;
	esac
}
# a section of a man page: .SH NAME up to the next .SH
section() {
	awk -v s="$2" '/^\.SH/ { on = $0 == ".SH " s || $0 == ".SH \"" s "\"" }
	    on' "$1"
}
fail=0 n=0
for p in "$@"; do
	n=$((n + 1))
	page=$top/man/$p.1
	if [ ! -x "$B/bin/$p" ]; then
		echo "FAIL $p: a page, but no program $B/bin/$p"
		fail=$((fail + 1))
		continue
	fi
	"$B/bin/$p" --help >"$tmp/help" 2>&1
	for m in $(modes "$p"); do
		"$B/bin/$p" $m --help >>"$tmp/help" 2>&1
	done
	opts <"$tmp/help" >"$tmp/h"
	{ section "$page" SYNOPSIS; section "$page" OPTIONS; } | opts >"$tmp/m"
	section "$page" OPTIONS | awk 'tag { print; tag = 0 } /^\.TP/ { tag = 1 }' |
	    opts >"$tmp/t"
	miss=$(comm -23 "$tmp/h" "$tmp/m" | tr '\n' ' ')
	extra=$(comm -13 "$tmp/h" "$tmp/t" | tr '\n' ' ')
	if [ -n "$miss" ] || [ -n "$extra" ]; then
		fail=$((fail + 1))
		[ -n "$miss" ] && echo "FAIL $p: in --help, not in $p(1): $miss"
		[ -n "$extra" ] && echo "FAIL $p: in $p(1) OPTIONS, not in --help: $extra"
	fi
done
echo "options against --help: $((n - fail)) pages passed, $fail failed"
[ $fail -eq 0 ]
