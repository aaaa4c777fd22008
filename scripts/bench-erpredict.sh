# Sourced by bench.sh.  1e6 predictions from a degree 11,11,4 model in
# (x, v, I) (fitted here to generated damper-like records) through
# erpredict, against mawk evaluating the same model file term by term on
# the first 20,000 records, scaled to 1e6 (said in the line).
command -v mawk >/dev/null || { echo "erpredict: mawk not installed, skipped"; return 0; }
mawk 'BEGIN { srand(5); print "x,v,I,f"
	for (i = 0; i < 1000000; i++) {
		x = 0.048 * rand() - 0.024; v = 0.17 * rand() - 0.085
		I = int(rand() * 5) * 0.25
		f = (200 + 900 * I) * (v > 0 ? 1 : -1) * (1 - exp(-(v < 0 ? -v : v) / 0.01)) + 2000 * v + 5000 * x
		printf "%.6g,%.6g,%g,%.6g\n", x, v, I, f } }' >"$tmp/pred.csv"
head -200001 "$tmp/pred.csv" | erfit --vars x,v,I --target f --degree 11,11,4 >"$tmp/pred.model"
head -20001 "$tmp/pred.csv" >"$tmp/pred20k.csv"
m=$(best 1 "mawk -F, -v model=$tmp/pred.model '
	BEGIN { while ((getline l < model) > 0) {
		if (l ~ /^# lower/) { split(l, lo, \" \") }
		else if (l ~ /^# upper/) { split(l, hi, \" \") }
		else if (l !~ /^#/) { split(l, r, \" \"); n++; ii[n] = r[1]; jj[n] = r[2]; kk[n] = r[3]; c[n] = r[4] } } }
	NR == 1 { print \$0 \",f_hat\"; next }
	{ for (d = 1; d <= 3; d++) { u = (2 * \$d - hi[d + 2] - lo[d + 2]) / (hi[d + 2] - lo[d + 2])
		if (u > 1) u = 1; if (u < -1) u = -1; T[d, 0] = 1; T[d, 1] = u
		for (k = 2; k <= 11; k++) T[d, k] = 2 * u * T[d, k - 1] - T[d, k - 2] }
	  s = 0; for (q = 1; q <= n; q++) s += c[q] * T[1, ii[q]] * T[2, jj[q]] * T[3, kk[q]]
	  printf \"%s,%.17g\\n\", \$0, s }' $tmp/pred20k.csv")
e=$(best 3 "erpredict -m $tmp/pred.model <$tmp/pred.csv 2>/dev/null")
ms=$(echo "$m" | awk '{ printf "%.3f", $1 * 50 }')
echo "erpredict: 1e6 predictions, degree 11,11,4: erpredict ${e} s ($(echo "$e" | awk '{ printf "%.0f", 1e6 / $1 }') records/s), mawk ${m} s for 20,000 (${ms} s scaled to 1e6): erpredict is $(ratio "$ms" "$e")x mawk's speed"
