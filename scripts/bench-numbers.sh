# Sourced by bench.sh.  Parse and re-print every number of a 1e6-record,
# 6-column numeric CSV: erkit's reader and shortest printer (the cost
# every record-wise filter pays) against mawk printing %.17g.
command -v mawk >/dev/null || { echo "numbers: mawk not installed, skipped"; return 0; }
mawk 'BEGIN { srand(2026); print "t,x,v,E,f,Q"
	for (i = 0; i < 1000000; i++)
		printf "%.6f,%.9g,%.9g,%.3g,%.17g,%.17g\n", i * 1e-3,
		    0.025 * sin(i * 1e-3), 0.05 * cos(i * 1e-3),
		    int(rand() * 6) * 0.5, 800 * (rand() - 0.5),
		    (rand() - 0.5) * 10 ^ (int(rand() * 8) - 7) }' >"$tmp/num.csv"
m=$(best 3 "mawk -F, 'NR > 1 { printf \"%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\\n\", \$1, \$2, \$3, \$4, \$5, \$6 }' $tmp/num.csv")
e=$(best 3 "reprint <$tmp/num.csv")
echo "numbers: 1e6 records x 6 numbers parsed and printed: reprint ${e} s, mawk %.17g ${m} s: erkit is $(ratio "$m" "$e")x mawk's speed"
