#!/bin/sh
# erfit for tests/examples.sh: several pages fit the same model to the
# same records (erfit(1), erpredict(1) and the README fit mr-sine at
# 11,11,4), and erfit with the same arguments and input writes the same
# bytes, so a repeat is served from the first run's output.  Runs that
# write or read files named in the arguments (-o, --merge) are not cached.
# Environment: ERKIT_ERFIT the real program, ERKIT_ERFIT_CACHE a directory.
real=${ERKIT_ERFIT:?}
c=${ERKIT_ERFIT_CACHE:?}
for a in "$@"; do
	case $a in -o*|--output*|--merge) exec "$real" "$@" ;; esac
done
t=$(mktemp "$c/in.XXXXXX") || exit 2
cat >"$t"
k=$({ printf '%s\n' "$@"; cksum <"$t"; } | cksum | tr ' ' _)
# the first run holds a lock; one started meanwhile waits for its output
# (up to 20 minutes, then runs itself)
if [ ! -f "$c/$k.st" ] && ! mkdir "$c/$k.lock" 2>/dev/null; then
	i=0
	while [ ! -f "$c/$k.st" ] && [ $i -lt 1200 ]; do
		sleep 1
		i=$((i + 1))
	done
fi
if [ ! -f "$c/$k.st" ]; then
	"$real" "$@" <"$t" >"$t.out" 2>"$t.err"
	echo $? >"$t.st"
	mv "$t.out" "$c/$k.out"
	mv "$t.err" "$c/$k.err"
	mv "$t.st" "$c/$k.st"
fi
rm -f "$t"
cat "$c/$k.out"
cat "$c/$k.err" >&2
exit "$(cat "$c/$k.st")"
