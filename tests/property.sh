#!/bin/sh
# Nothing lost: each record-wise program gets random valid files (CSV or
# TSV, CR LF mixed with LF, comments and blank lines anywhere, an unused
# column of awkward text) with bad lines injected at random places (not
# numbers, blanks, NA, inf, nan, ragged lines, text after a closing quote,
# bytes that are not UTF-8, physically impossible values).  Checked:
#   -k       the output has exactly the input's lines in the input's order,
#            each record's bytes followed by its results, comments and
#            blank lines unchanged; good records end in ",ok", bad ones do
#            not; exit 1 and "N bad records of M" exactly when there are
#            bad ones;
#   default  the output is exactly the lines before the first bad record,
#            exit 1, and the one message names that record's line.
# Usage: sh tests/property.sh BUILDDIR [rounds per program]
set -u
B=${1:?usage: property.sh BUILDDIR [rounds]}
rounds=${2:-15}
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
test_builddir
test_path
test_tmp property
hand_model "$tmp/hand.model"

# program, its options, its used columns, and the physically impossible
# values of some of them (COLUMN=VALUE ...)
progs='erflow erdamp ertransient erpredict passthru'
setup() {
	case $1 in
	erflow)	opts='--b 0.1 --eta 0.1'; cols='Q h tau_y U'
		phys='h=0 h=-1e-3 tau_y=-1 h=-0' ;;
	erdamp)	opts='--thick 4.76e-3 --l 0.356 --b 0.254 --hi 0.78e-3
		    --eta 0.01'; cols='plates v tau_y'
		phys='plates=2 plates=0 plates=2.5 tau_y=-5' ;;
	ertransient) opts='--eta 0.1'; cols='h rho U0'
		phys='h=0 rho=0 rho=-1000 U0=0' ;;
	erpredict) opts="-m $tmp/hand.model"; cols='x v'
		phys='x=inf v=-inf' ;;
	passthru) opts=''; cols='a b c'; phys='b=-1 c=0 c=-2' ;;
	esac
}

# gen.awk: write the input (file "in") and what each line is (file
# "truth": H header, C comment, B blank, G good record, X bad record)
cat >"$tmp/gen.awk" <<'EOF'
function pick(n) { return int(rand() * n) }
function u(lo, hi) { return lo + (hi - lo) * rand() }
function good(c) {
	if (c == "Q") return sprintf("%.6g", (pick(2) ? 1 : -1) * u(1e-6, 1e-4))
	if (c == "h") return sprintf("%.6g", u(0.5e-3, 2e-3))
	if (c == "tau_y") return sprintf("%.6g", pick(4) ? u(0, 2000) : 0)
	if (c == "U") return sprintf("%.6g", pick(2) ? u(-0.1, 0.1) : 0)
	if (c == "plates") return 2 * pick(5) + 1
	if (c == "v") return sprintf("%.6g", prog == "erdamp" ? u(-1, 1) : u(0, 2))
	if (c == "rho") return sprintf("%.6g", u(500, 3000))
	if (c == "U0") return sprintf("%.6g", (pick(2) ? 1 : -1) * u(1e-3, 1))
	if (c == "x") return sprintf("%.6g", u(-1, 1))
	if (c == "a") return sprintf("%.6g", u(-100, 100))
	if (c == "b") return sprintf("%.6g", u(0, 100))
	if (c == "c") return sprintf("%.6g", u(0.1, 10))
	return "?"
}
function note() {
	k = pick(6)
	if (k == 0) return ""
	if (k == 1) return "run " pick(100)
	if (k == 2) return "5\" gap"
	if (k == 3) return "N/A"
	if (k == 4) return tab ? "a, b" : "\"a, b\"\"c\""
	return "20\260C"
}
function join(f, n,    s, i) {
	s = f[1]
	for (i = 2; i <= n; i++) s = s D f[i]
	return s
}
function line(s, t) {
	printf "%s%s\n", s, pick(4) ? "" : "\r" >"in"
	print t >"truth"
}
function fillers(    k) {
	while (pick(4) == 0) {
		k = pick(3)
		if (k == 0) line("# comment " pick(1000), "C")
		else if (k == 1) line("", "B")
		else line("#", "C")
	}
}
BEGIN {
	srand(seed)
	tab = pick(3) == 0
	D = tab ? "\t" : ","
	nc = split(cols, col, " ")
	np = split(phys, ph, " ")
	split("12abc 0x10 NA inf nan -inf 1e999 1..2 - +-1 1e", tok, " ")
	ntok = 11
	# the columns in a random order, with the note somewhere
	for (i = 1; i <= nc; i++) { j = 1 + pick(i); order[i] = order[j]; order[j] = i }
	nf = nc + 1; at = 1 + pick(nf)
	for (i = j = 1; i <= nf; i++) name[i] = i == at ? "note" : col[order[j++]]
	fillers()
	line(join(name, nf), "H")
	n = 10 + pick(40)
	for (r = 0; r < n; r++) {
		fillers()
		for (i = 1; i <= nf; i++) f[i] = name[i] == "note" ? note() : good(name[i])
		if (pick(4)) { line(join(f, nf), "G"); continue }
		k = pick(8)
		do i = 1 + pick(nf); while (name[i] == "note")
		if (k <= 2) f[i] = tok[1 + pick(ntok)]
		else if (k == 3) f[i] = ""
		else if (k == 4) f[i] = tab ? "1,5" : "\"1,5\""
		else if (k == 5 && np > 0) {
			split(ph[1 + pick(np)], kv, "=")
			for (i = 1; i <= nf; i++) if (name[i] == kv[1]) f[i] = kv[2]
		} else if (k == 5) f[i] = "\377\376"
		if (k == 6) {	# too few fields (never an empty line)
			s = join(f, nf - 1 - pick(nf - 1))
			line(s == "" ? "-" : s, "X")
			continue
		}
		if (k == 7) {
			if (tab || pick(2)) { line(join(f, nf) D "extra", "X"); continue }
			f[i] = "\"" f[i] "\"x"
		}
		line(join(f, nf), "X")
	}
	fillers()
}
EOF

# check.awk: the output against the input and the truth (mode k or d)
cat >"$tmp/check.awk" <<'EOF'
function fail(why) { print prog " round " round " (" mode "): " why; bad = 1; exit 1 }
FILENAME == ARGV[1] { t[++nt] = $0; if ($0 == "X" && !first) first = nt; next }
FILENAME == ARGV[2] { sub(/\r$/, ""); in_[++ni] = $0; next }
{ out[++no] = $0 }
END {
	if (bad) exit 1
	D = in_[1] ~ /\t/ ? "\t" : ","
	for (i = 1; i <= nt; i++) if (t[i] == "H") { D = index(in_[i], "\t") ? "\t" : ","; break }
	want = mode == "k" || !first ? ni : first - 1
	if (no != want) fail(no " output lines, expected " want)
	for (i = 1; i <= want; i++) {
		o = out[i]; s = in_[i]
		if (t[i] == "C" || t[i] == "B") {
			if (o != s) fail("line " i " (" t[i] ") changed: " o)
			continue
		}
		if (substr(o, 1, length(s) + 1) != s D)
			fail("line " i " does not start with the input line: " o)
		if (mode != "k" || t[i] == "H") continue
		ok = o ~ /,ok$/ || o ~ /\tok$/
		if (t[i] == "G" && !ok) fail("good line " i " not ok: " o)
		if (t[i] == "X" && ok) fail("bad line " i " marked ok: " o)
	}
}
EOF

fails=0 runs=0
for p in $progs; do
	setup $p
	r=1
	while [ $r -le $rounds ]; do
		seed=$(( r * 7919 + ${#p} * 104729 ))
		(cd "$tmp" && rm -f in truth &&
		    awk -v seed=$seed -v prog=$p -v cols="$cols" -v phys="$phys" \
		    -f gen.awk) || exit 1
		nbad=$(grep -c '^X$' "$tmp/truth")
		nrec=$(grep -c '^[GX]$' "$tmp/truth")
		firstbad=$(grep -n '^X$' "$tmp/truth" | sed -n '1s/:.*//p')
		for mode in k d; do
			runs=$((runs + 1))
			k=; [ $mode = k ] && k=-k
			# shellcheck disable=SC2086
			$p $k $opts <"$tmp/in" >"$tmp/out" 2>"$tmp/err"
			st=$?
			msg=
			if ! awk -v prog=$p -v round=$r -v mode=$mode \
			    -f "$tmp/check.awk" "$tmp/truth" "$tmp/in" \
			    "$tmp/out"; then
				msg=output
			elif [ $mode = k ] && [ $nbad -gt 0 ]; then
				rec=records; [ $nbad = 1 ] && rec=record
				[ $st = 1 ] && [ "$(cat "$tmp/err")" = \
				    "$p: $nbad bad $rec of $nrec" ] ||
				    msg="status $st, stderr: $(cat "$tmp/err")"
			elif [ $nbad -gt 0 ]; then
				[ $st = 1 ] && [ "$(wc -l <"$tmp/err")" = 1 ] &&
				    grep -q "^$p: line $firstbad[:,] " "$tmp/err" ||
				    msg="status $st, stderr: $(cat "$tmp/err")"
			else
				[ $st = 0 ] && [ ! -s "$tmp/err" ] ||
				    msg="status $st, stderr: $(cat "$tmp/err")"
			fi
			if [ -n "$msg" ]; then
				fails=$((fails + 1))
				echo "FAIL property $p seed $seed ($mode): $msg"
				cp "$tmp/in" "$tmp/../erkit-property-$p-$seed.in" \
				    2>/dev/null &&
				    echo "  input kept in ${TMPDIR:-/tmp}/erkit-property-$p-$seed.in"
				r=$rounds	# one failure per program is enough
			fi
		done
		r=$((r + 1))
	done
done
echo "property ($(basename "$B")): $runs runs, $fails failed"
[ $fails -eq 0 ]
