#!/bin/sh
# The examples of the man pages and the README, run as a reader would
# paste them, with what the text says of their output checked.
#
# A man page declares each example block (.EX ... .EE) with roff comments
# between the previous .EE and its .EX (the reader never sees them):
#   .\" ex: run        the block is shell commands, run as one script
#   .\" ex: output     the block is exactly what the run block before it
#                      writes on standard output
#   .\" ex: session    "$ " lines are commands (with their continuation
#                      lines, run in one shell), each followed by exactly the
#                      output it writes
#                      (its standard output, then its standard error); a gnuplot command's output, a
#                      drawing, is not compared but it must say
#                      nothing on stderr (without gnuplot it is skipped)
#   .\" ex: needs data gnuplot ...   the block reads the measured records
#                      (ERKIT_DATA, tests/data.sh), runs gnuplot, or another
#                      command (parallel) that may not be installed; without
#                      them it is skipped, and named on one line; "slow"
#                      blocks run with ERKIT_CHECK_ALL=1 (make check-all)
#   .\" ex: setup CMD  a hidden line run first, in the same shell (make an
#                      input file the text presumes, or d=$ERKIT_DATA)
#   .\" ex: check CMD  an assertion run after the block, in its directory;
#                      $OUT and $ERR are files holding the block's standard
#                      output and error (a session's: its last command's)
#   .\" ex: status N   the run block's exit status (default 0)
# Every block in a page's EXAMPLES section must declare one of run,
# session or output; blocks elsewhere are run when they declare one.  A
# page's blocks run in order in one scratch directory, so files made by one
# are there for the next.  A page without EXAMPLES passes with nothing run.
#
# The README's indented blocks are declared in tests/examples-README (see
# there); it runs in a scratch copy of the project, with bin/ on PATH.
# A repeated erfit run (same arguments, same input) is served from the
# first one's output: tests/examples-erfit.sh.
#
# Usage: sh tests/examples.sh [-jN] B [page ...]  (page: man/NAME or README)
set -u
jobs=1
case ${1:-} in -j*) jobs=${1#-j}; shift ;; esac
case $jobs in ''|*[!0-9]*|0) echo "examples.sh: -j wants a count" >&2; exit 2 ;; esac
B=${1:?usage: examples.sh [-jN] BUILDDIR [page ...]}
shift
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
test_builddir
PATH=$B/bin:$PATH
GNUTERM=dumb
export PATH GNUTERM
test_tmp examples
. "$top/tests/data.sh"
erkit_data "$tmp" || exit 1
have_gnuplot=0
command -v gnuplot >/dev/null 2>&1 && have_gnuplot=1

if [ $# -eq 0 ]; then
	# the longest first: the pages with the most blocks that read the
	# measured records
	set -- $(for pg in "$top"/man/*.[1-9]; do
		echo "$(grep -c '^\.\\" ex: needs.*data' "$pg") $pg"
	    done | sort -k1,1nr -k2 | cut -d' ' -f2-) README
fi
mkdir "$tmp/res" "$tmp/claim"
# a repeated erfit run is served from the first (tests/examples-erfit.sh;
# ERKIT_EXAMPLES_CACHE=0: run every one)
if [ "${ERKIT_EXAMPLES_CACHE:-1}" = 1 ]; then
	mkdir "$tmp/wrap" "$tmp/cache"
	printf '#!/bin/sh\nexec sh "%s" "$@"\n' "$top/tests/examples-erfit.sh" \
	    >"$tmp/wrap/erfit"
	chmod +x "$tmp/wrap/erfit"
	ERKIT_ERFIT=$B/bin/erfit ERKIT_ERFIT_CACHE=$tmp/cache
	export ERKIT_ERFIT ERKIT_ERFIT_CACHE
	PATH=$tmp/wrap:$PATH
fi

# run_page PAGE: its blocks; the result in $tmp/res/NAME: "pass N",
# "fail N" or "none", then "skip WHAT" lines; failures on stdout
run_page() {
	page=$1
	name=$(basename "$page")
	p=$tmp/p-$name
	opath=$PATH
	mkdir -p "$p/b" "$p/w"
	res=$tmp/res/$name
	: >"$p/b/undeclared"
	if [ "$name" = README ]; then
		(cd "$top" && tar cf - --exclude=./obj-san --exclude=./obj-fuzz \
		    --exclude=./report --exclude=./demo-out --exclude=./.git .) |
		    (cd "$p/w" && tar xf -)
		awk -v D="$p/b" -f "$top/tests/examples-readme.awk" \
		    "$top/tests/examples-README" "$top/README" >"$p/page" &&
		    awk -v D="$p/b" -f "$top/tests/examples-extract.awk" "$p/page"
		PATH=$p/w/bin:$PATH
		[ -d "$tmp/wrap" ] && PATH=$tmp/wrap:$PATH
		if [ -n "$ERKIT_DATA" ]; then
			mkdir "$p/shared"
			ln -s "$ERKIT_DATA" "$p/shared/data"
		fi
	else
		awk -v D="$p/b" -f "$top/tests/examples-extract.awk" "$page"
	fi
	nfail=0 nrun=0 skipped=
	if [ -s "$p/b/undeclared" ]; then
		sed "s|^[^:]*/|FAIL |" "$p/b/undeclared"
		nfail=$((nfail + 1))
	fi
	n=1 skipout=0
	while [ -f "$p/b/$n.kind" ]; do
		kind=$(cat "$p/b/$n.kind")
		at=$name:$(cat "$p/b/$n.line")
		why=
		for need in $(cat "$p/b/$n.needs"); do
			case $need in
			data) [ -n "$ERKIT_DATA" ] || why="$why data" ;;
			slow) [ "${ERKIT_CHECK_ALL:-0}" = 1 ] ||
				why="$why slow(check-all)" ;;
			*) command -v "$need" >/dev/null 2>&1 ||
				why="$why $need" ;;
			esac
		done
		if [ "$kind" = output ] && [ $skipout = 1 ]; then
			why=after-a-skipped-block
		fi
		skipout=0
		if [ -n "$why" ]; then
			skipped="$skipped $at($(echo $why | tr " " ,))"
			skipout=1
			n=$((n + 1))
			continue
		fi
		nrun=$((nrun + 1))
		OUT=$p/out ERR=$p/err
		export OUT ERR
		case $kind in
		run)
			cat "$p/b/$n.setup" "$p/b/$n.body" >"$p/script"
			(cd "$p/w" && sh "$p/script" >"$OUT" 2>"$ERR")
			st=$? want=0
			[ -f "$p/b/$n.status" ] && want=$(cat "$p/b/$n.status")
			if [ "$st" != "$want" ]; then
				echo "FAIL $at: exit status $st, expected $want:"
				head -10 "$ERR"
				nfail=$((nfail + 1))
			fi ;;
		output)
			if ! cmp -s "$p/b/$n.body" "$OUT"; then
				echo "FAIL $at: the output differs from the page's:"
				diff "$p/b/$n.body" "$OUT" | head -20
				nfail=$((nfail + 1))
			fi ;;
		session)
			# one shell for all the commands, as a reader types them;
			# a marker line after each splits the outputs
			cp "$p/b/$n.setup" "$p/script"
			k=1
			while [ -f "$p/b/$n.c$k" ]; do
				if head -1 "$p/b/$n.c$k" | grep -q '^gnuplot' &&
				    [ $have_gnuplot = 0 ]; then
					skipped="$skipped $at/$k(gnuplot)"
					echo : >>"$p/script"
				else
					cat "$p/b/$n.c$k" >>"$p/script"
				fi
				echo "echo '@@ex $k'; echo '@@ex $k' >&2" >>"$p/script"
				k=$((k + 1))
			done
			(cd "$p/w" && sh "$p/script" >"$p/sout" 2>"$p/serr")
			rm -f "$p"/o.* "$p"/e.*
			awk -v f="$p/o." '/^@@ex [0-9]+$/ { k++; next }
			    { print >(f (k + 1)) }' "$p/sout"
			awk -v f="$p/e." '/^@@ex [0-9]+$/ { k++; next }
			    { print >(f (k + 1)) }' "$p/serr"
			k=1
			while [ -f "$p/b/$n.c$k" ]; do
				touch "$p/o.$k" "$p/e.$k"
				cp "$p/o.$k" "$OUT"
				cp "$p/e.$k" "$ERR"
				if head -1 "$p/b/$n.c$k" | grep -q '^gnuplot'; then
					if [ -s "$ERR" ]; then
						echo "FAIL $at: command $k, gnuplot:"
						head -10 "$ERR"
						nfail=$((nfail + 1))
					fi
				else
					cat "$OUT" "$ERR" >"$p/both"
					if ! cmp -s "$p/b/$n.o$k" "$p/both"; then
						echo "FAIL $at: command $k," \
						    "$(head -1 "$p/b/$n.c$k" | cut -c1-50):" \
						    "the output differs from the page's:"
						diff "$p/b/$n.o$k" "$p/both" | head -20
						nfail=$((nfail + 1))
					fi
				fi
				k=$((k + 1))
			done ;;
		esac
		while IFS= read -r c; do
			if ! (cd "$p/w" && sh -c "$c") </dev/null >"$p/chk" 2>&1; then
				printf "FAIL %s: check failed: %s\n" "$at" "$c"
				head -10 "$p/chk"
				nfail=$((nfail + 1))
			fi
		done <"$p/b/$n.check"
		n=$((n + 1))
	done
	if [ $nfail -gt 0 ]; then
		echo "fail $nrun" >"$res"
	elif [ $nrun -gt 0 ] || [ -n "$skipped" ]; then
		echo "pass $nrun" >"$res"
	else
		echo "none 0" >"$res"
	fi
	for s in $skipped; do
		echo "skip $s" >>"$res"
	done
	PATH=$opath
}

worker() {
	shift
	for pg in "$@"; do
		mkdir "$tmp/claim/$(basename "$pg")" 2>/dev/null || continue
		case $pg in /*) ;; README) pg=$top/README ;; *) pg=$top/$pg ;; esac
		run_page "$pg"
	done
}
echo "examples ($(basename "$B")): $# pages, $jobs at a time"
test_workers "$jobs" worker "$@"

pass=0 fail=0 blocks=0 none= skipped=
for pg in "$@"; do
	r=$tmp/res/$(basename "$pg")
	if [ ! -f "$r" ]; then
		echo "FAIL $pg: not run"
		fail=$((fail + 1))
		continue
	fi
	set -- $(head -1 "$r")
	blocks=$((blocks + $2))
	case $1 in
	pass) pass=$((pass + 1)) ;;
	fail) fail=$((fail + 1)) ;;
	none) none="$none $(basename "$pg")" ;;
	esac
	skipped="$skipped$(sed -n 's/^skip / /p' "$r" | tr -d '\n')"
done
[ -n "$none" ] && echo "examples: no examples in:$none"
if [ -n "$skipped" ]; then
	echo "examples: skipped, each with why (data: without the measured records, $ERKIT_DATA_HINT; slow(check-all): run by make check-all; else the command it needs):$skipped"
fi
echo "examples ($(basename "$B")): $blocks blocks; pages $pass passed, $fail failed"
[ $fail -eq 0 ]
