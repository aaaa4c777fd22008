#!/bin/sh
# Lint every man page in man/ (sections 1 and 7): with mandoc -Tlint
# where mandoc is installed, otherwise with groff -ww -z -man.  Any
# warning fails the page; the script exits 1 when a page fails.
# Usage: sh tests/lint-man.sh [page ...]
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"

if command -v mandoc >/dev/null 2>&1; then
	# -W warning: warnings and worse; style hints are not failures.
	lint() { mandoc -Tlint -W warning "$1" 2>&1; }
elif command -v groff >/dev/null 2>&1; then
	# groff exits 0 on warnings: anything it says is a failure.
	lint() { groff -ww -z -man "$1" 2>&1; }
else
	echo "lint-man: neither mandoc nor groff is installed" >&2
	exit 1
fi

if [ $# -eq 0 ]; then
	set -- "$top"/man/*.[17]
fi
pass=0 fail=0
for page in "$@"; do
	if [ ! -f "$page" ]; then
		echo "lint-man: no man pages in $top/man" >&2
		exit 1
	fi
	name=${page#"$top"/}
	out=$(lint "$page")
	st=$?
	if [ $st -ne 0 ] || [ -n "$out" ]; then
		echo "FAIL $name:"
		printf '%s\n' "$out" | sed 's/^/    /'
		fail=$((fail + 1))
	else
		pass=$((pass + 1))
	fi
done
if [ $fail -gt 0 ]; then
	echo "man pages: $pass passed, $fail failed"
	exit 1
fi
echo "man pages: $pass passed, 0 failed"
