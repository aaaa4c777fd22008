#!/bin/sh
# Flat memory: the record-wise programs stream in memory bounded by the
# longest record, not by the number of records.  Runs N records through
# erflow (the slit solver, every result column) and erpredict (a model of
# two variables), and checks that the peak resident set stays under a
# fixed bound and does not grow from 10 thousand records to N.
# Usage: sh tests/rss.sh BUILDDIR [N [BOUND_KB]]
#   make check: N = 1 million;  make stress: N = 10 million.
set -u
B=${1:?usage: rss.sh BUILDDIR [records [bound KB]]}
n=${2:-1000000}
bound=${3:-16384}
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
test_builddir
test_tmp rss

# peak RSS of a command, from wait4() (no GNU time needed)
cat >"$tmp/maxrss.c" <<'EOF'
#include <sys/resource.h>
#include <sys/wait.h>
#include <stdio.h>
#include <unistd.h>

int
main(int argc, char **argv)
{
	struct rusage ru;
	pid_t pid;
	int st;

	if (argc < 2)
		return 2;
	if ((pid = fork()) == 0) {
		execvp(argv[1], argv + 1);
		_exit(127);
	}
	if (pid < 0 || wait4(pid, &st, 0, &ru) < 0)
		return 2;
	/* the peak in KB and the exit status, as the last line */
	fprintf(stderr, "%ld %d\n", ru.ru_maxrss, WIFEXITED(st) ?
	    WEXITSTATUS(st) : 128 + WTERMSIG(st));
	return 0;
}
EOF
${CC:-cc} -O1 -o "$tmp/maxrss" "$tmp/maxrss.c" || exit 1

hand_model "$tmp/hand.model"

# records N: varied values (every profile type of the slit), checked count
flow() {
	awk -v n=$1 'BEGIN { print "Q,h,tau_y,U"
		for (i = 0; i < n; i++)
			printf "%.6g,%.4g,%d,%.3g\n", (i % 7 - 3) * 1e-5 + 1e-7,
			    1e-3 + (i % 11) * 1e-4, (i % 5) * 500, (i % 3 - 1) * 0.05 }'
}
model() {
	awk -v n=$1 'BEGIN { print "x,v,f"
		for (i = 0; i < n; i++)
			printf "%.4g,%.4g,%d\n", (i % 201) / 100 - 1, (i % 97) / 48, i % 3 }'
}
fails=0
run() {	# records generator command...: the peak RSS in KB, or "fail"
	recs=$1 gen=$2
	shift 2
	out=$($gen $recs | "$tmp/maxrss" "$@" 2>"$tmp/rss" | wc -l)
	if [ $out != $((recs + 1)) ] || [ "$(tail -1 "$tmp/rss" |
	    cut -d' ' -f2)" != 0 ]; then
		echo "FAIL rss $1: $out lines for $recs records:" >&2
		cat "$tmp/rss" >&2
		echo fail
		return
	fi
	tail -1 "$tmp/rss" | cut -d' ' -f1
}
for p in erflow erpredict; do
	if [ $p = erflow ]; then
		set -- flow "$B/bin/erflow" --b 0.1 --eta 0.1
	else
		set -- model "$B/bin/erpredict" -m "$tmp/hand.model"
	fi
	small=$(run 10000 "$@")
	big=$(run $n "$@")
	if [ $small = fail ] || [ $big = fail ]; then
		fails=$((fails + 1))
	elif [ $big -gt $bound ] || [ $big -gt $((small + 1024)) ]; then
		echo "FAIL rss $p: peak $big KB for $n records, $small KB" \
		    "for 10000 (bound $bound KB, growth at most 1024 KB)"
		fails=$((fails + 1))
	else
		echo "rss $p: $n records, peak $big KB ($small KB for 10000)"
	fi
done
[ $fails -eq 0 ]
