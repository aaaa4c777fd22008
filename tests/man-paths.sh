#!/bin/sh
# Installed man pages stand alone: make install puts them in a scratch
# DESTDIR, and none of their text (roff comments aside, which no reader
# sees) names a file of the project that is not installed: PHYSICS.md and
# the other *.md, ../shared/data, tests/, scripts/, cmd/, lib/, data/,
# obj/, bin/, report/.
# Usage: sh tests/man-paths.sh
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
test_tmp manpaths
# the pages as make install installs them (no build needed for these)
(cd "$top" && make -s install-man DESTDIR="$tmp/root" PREFIX=/usr) ||
    { echo "FAIL man-paths: make install-man failed"; exit 1; }
pass=0 fail=0
for page in "$tmp"/root/usr/share/man/man*/*; do
	name=$(basename "$page")
	grep -v '^\.\\"' "$page" | sed 's/\\-/-/g; s/\\f[BIRP]//g' |
	    grep -n -E '[A-Za-z]+\.md\b|\.\./shared|shared/data|(^|[^A-Za-z0-9_.-])(tests|scripts|cmd|lib|data|obj|bin|report)/' \
	    >"$tmp/hits"
	if [ -s "$tmp/hits" ]; then
		echo "FAIL $name names project files that are not installed:"
		sed 's/^/    /' "$tmp/hits" | head -10
		fail=$((fail + 1))
	else
		pass=$((pass + 1))
	fi
done
echo "installed man pages without project paths: $pass passed, $fail failed"
[ $fail -eq 0 ] && [ $pass -gt 0 ]
