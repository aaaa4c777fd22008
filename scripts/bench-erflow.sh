# Sourced by bench.sh.  1e6 records of random lab-range slits through erflow
# (exact solve, every column) against mawk computing only the
# approximation (3.21) and three columns (T, P_approx, dpdx) on the same file.
command -v mawk >/dev/null || { echo "erflow: mawk not installed, skipped"; return 0; }
mawk 'BEGIN { srand(3); print "Q,U,tau_y,eta,h,b"
	for (i = 0; i < 1000000; i++)
		printf "%.6g,%.6g,%.6g,%.4g,%.4g,%.4g\n",
		    (rand() < 0.8 ? 1 : -1) * 10 ^ (-7 + 4 * rand()),
		    (rand() < 0.5 ? 0 : (rand() - 0.5)),
		    10000 * rand(), 0.01 + 2 * rand(),
		    0.0005 + 0.0025 * rand(), 0.03 + 0.27 * rand() }' >"$tmp/slit.csv"
m=$(best 3 "mawk -F, 'NR == 1 { print \$0 \",T,P_approx,dpdx\"; next }
	{ T = \$3 * \$6 * \$5 * \$5 / (12 * \$1 * \$4); if (T < 0) T = -T
	  P = 1 + 2.07 * T + T / (1 + 0.4 * T)
	  printf \"%s,%.17g,%.17g,%.17g\\n\", \$0, T, P, P * 12 * \$1 * \$4 / (\$6 * \$5 * \$5 * \$5) }' $tmp/slit.csv")
e=$(best 3 "erflow <$tmp/slit.csv")
n=$(erflow <"$tmp/slit.csv" | wc -l)
echo "erflow: 1e6 slits, exact, 13 columns: erflow ${e} s ($(echo "$e" | awk '{ printf "%.0f", 1e6 / $1 }') records/s), mawk (3.21) only ${m} s: erflow is $(ratio "$m" "$e")x mawk's speed ($n lines out)"
