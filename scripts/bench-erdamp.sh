# Sourced by bench.sh.  1e6 records of velocity and field through erdamp
# for the large device with unequal gaps (hi 0.78 mm, ho 1.17 mm): the
# exact split solved per record, every column, against mawk computing only
# the equal-flow design force (6.1), (3.21), (6.2) on the same file.
command -v mawk >/dev/null || { echo "erdamp: mawk not installed, skipped"; return 0; }
mawk 'BEGIN { srand(5); print "v,E"
	for (i = 0; i < 1000000; i++)
		printf "%.6g,%.4g\n", (rand() - 0.5) * 0.4, 3.5 * rand() }' \
    >"$tmp/damp.csv"
dev="--plates 9 --thick 4.76e-3 --l 0.356 --b 0.254 --hi 0.78e-3 --ho 1.17e-3 --eta 0.01 --alpha 15.5 --beta 1.86"
m=$(best 3 "mawk -F, 'NR == 1 { print \$0 \",tau_y,f_design\"; next }
	{ ty = 15.5 * (\$2 < 0 ? -\$2 : \$2) ^ 1.86
	  Q = 0.254 * (9 * 4.76e-3 + 8 * 0.78e-3 + 2 * 1.17e-3) * \$1 / 10
	  a = Q < 0 ? -Q : Q; s = Q < 0 ? -1 : 1; pn = 12 * 0.01 * a / (0.254 * 0.78e-3 ^ 3)
	  T = ty * 0.254 * 0.78e-3 ^ 2 / (12 * a * 0.01)
	  P = 1 + 2.07 * T + T / (1 + 0.4 * T)
	  printf \"%s,%.17g,%.17g\\n\", \$0, ty, s * 9 * P * pn * 0.356 * (4.76e-3 + 0.78e-3) * 0.254 }' $tmp/damp.csv")
e=$(best 3 "erdamp $dev <$tmp/damp.csv")
n=$(erdamp $dev <"$tmp/damp.csv" | wc -l)
echo "erdamp: 1e6 records, exact unequal split, 9 columns: erdamp ${e} s ($(echo "$e" | awk '{ printf "%.0f", 1e6 / $1 }') records/s), mawk (6.2) with (3.21) only ${m} s: erdamp is $(ratio "$m" "$e")x mawk's speed ($n lines out)"
