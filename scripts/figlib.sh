# Shared by the scripts/fig-*.sh figure tables (sourced, not run).
# Programs come from ERKIT_BIN (default: bin/ of this tree), the project's
# sample data from ERKIT_DATA (default data/), the measured MR records from
# ERKIT_SHARED (default ../shared/data beside the tree).
top=$(cd "$(dirname "$0")/.." && pwd)
PATH=${ERKIT_BIN:-$top/bin}:$PATH
DATA=${ERKIT_DATA:-$top/data}
SHARED=${ERKIT_SHARED:-$top/../shared/data}
LC_ALL=C
export PATH LC_ALL

# records FILE...: the records of the files, without their comment lines,
# under the first file's header; each file after the first starts a new
# gnuplot data set (two blank lines).
records() {
	awk 'FNR == 1 { h = 0 }
		/^#/ { next }
		!h { h = 1; if (NR == FNR || !started) print; else printf "\n\n"
			started = 1; next }
		{ print }' "$@"
}

# large device and small device options of erdamp (PHYSICS.md section 3,
# as in scripts/make-data.sh)
LARGE='--plates 9 --thick 4.76e-3 --l 0.356 --b 0.254 --hi 0.78e-3 --ho 1.17e-3 --eta 0.01 --alpha 15.5 --beta 1.86'
SMALL='--plates 1 --thick 12.7e-3 --l 0.05 --b 0.15 --eta 0.35 --alpha 73.9 --beta 1.27'

# pick K NAME...: the named columns of a table on stdin, comments dropped;
# the header only when K is 0, otherwise two blank lines first (a new
# gnuplot data set).  Blank lines inside the table are kept.
pick() {
	k=$1; shift
	awk -F, -v k="$k" -v names="$*" '
		/^#/ { next }
		!n++ { m = split(names, want, " ")
			for (i = 1; i <= NF; i++) c[$i] = i
			for (j = 1; j <= m; j++) if (!(want[j] in c)) {
				print "pick: no column " want[j] > "/dev/stderr"; exit 1 }
			if (k > 0) { printf "\n\n"; next } }
		$0 == "" { print; next }
		{ s = $c[want[1]]; for (j = 2; j <= m; j++) s = s "," $c[want[j]]; print s }'
}
