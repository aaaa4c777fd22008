# Sourced by bench.sh.  Hysteretic models: (1) erpredict applying a
# Spencer model (Dyke et al. 1996, written out here) along 1e6 records,
# against mawk integrating the same equations by RK4 with 4 sub-steps a
# record on the first 20,000, scaled to 1e6; (2) erident fitting Spencer's
# model to the 185,594 mr-sine records (when ../shared/data is there, or
# ERKIT_DATA) on two threads against one, and against SciPy when
# python3 has it (not on the machines this was written on: said so).
command -v mawk >/dev/null || { echo "hysteresis: mawk not installed, skipped"; return 0; }
cat >"$tmp/dyke.model" <<'END'
# erident hysteresis model 1
# model spencer
# control u
# lag 190
alpha 14000 69500 0
c0 2100 350 0
c1 28300 295 0
k0 4690 0 0
k1 500 0 0
f0 0 0 0
gamma 3630000 0 0
beta 3630000 0 0
A 301 0 0
n 2 0 0
END
mawk 'BEGIN { print "t,x,v,u"; w = 2 * 3.14159265358979 * 2.5
	for (i = 0; i < 1000000; i++) { t = i * 0.0005
		printf "%.6f,%.9g,%.9g,%g\n", t, 0.01 * sin(w * t), 0.01 * w * cos(w * t), int(t / 2) % 2 * 2.25 } }' >"$tmp/hys.csv"
head -20001 "$tmp/hys.csv" >"$tmp/hys20k.csv"
m=$(best 1 "mawk -F, '
	function rate(z, y, x, v, u,   a, c0, c1, yd, w) {
		a = 14000 + 69500 * u; c0 = 2100 + 350 * u; c1 = 28300 + 295 * u
		yd = (a * z + c0 * v + 4690 * (x - y)) / (c0 + c1); w = v - yd
		dz = -3.63e6 * (w < 0 ? -w : w) * z * (z < 0 ? -z : z) - 3.63e6 * w * z * z + 301 * w
		dy = yd; f = c1 * yd + 500 * x }
	NR == 1 { print \$0 \",f_hat\"; next }
	NR == 2 { z = 0; y = \$2; uf = \$4 }
	NR > 2 { h = (\$1 - t0) / 4
		for (s = 0; s < 4; s++) { r0 = s / 4; r1 = (s + 0.5) / 4; r2 = (s + 1) / 4
			x0 = x1 + (\$2 - x1) * r0; v0 = v1 + (\$3 - v1) * r0
			xm = x1 + (\$2 - x1) * r1; vm = v1 + (\$3 - v1) * r1
			xe = x1 + (\$2 - x1) * r2; ve = v1 + (\$3 - v1) * r2
			uf += (\$4 - uf) * (1 - exp(-190 * h))
			rate(z, y, x0, v0, uf); az = dz; ay = dy
			rate(z + h / 2 * az, y + h / 2 * ay, xm, vm, uf); bz = dz; by = dy
			rate(z + h / 2 * bz, y + h / 2 * by, xm, vm, uf); cz = dz; cy = dy
			rate(z + h * cz, y + h * cy, xe, ve, uf)
			z += h / 6 * (az + 2 * bz + 2 * cz + dz); y += h / 6 * (ay + 2 * by + 2 * cy + dy) } }
	NR > 1 { rate(z, y, \$2, \$3, uf); printf \"%s,%.17g\\n\", \$0, f; t0 = \$1; x1 = \$2; v1 = \$3 }' $tmp/hys20k.csv")
e=$(best 3 "erpredict -m $tmp/dyke.model <$tmp/hys.csv")
ms=$(echo "$m" | awk '{ printf "%.3f", $1 * 50 }')
echo "hysteresis: Spencer along 1e6 records: erpredict ${e} s ($(echo "$e" | awk '{ printf "%.0f", 1e6 / $1 }') records/s), mawk RK4 (4 sub-steps) ${m} s for 20,000 (${ms} s scaled): erpredict is $(ratio "$ms" "$e")x mawk's speed"
data=${ERKIT_DATA:-$top/../shared/data}
if [ -d "$data/mr-sine" ]; then
	for f in "$data"/mr-sine/*.csv; do cat "$f"; done |
	    awk 'NR == 1 || !/^t,/' >"$tmp/sine.csv"
	t2=$(best 1 "erident hysteresis --control I --threads 2 -o $tmp/sp.model <$tmp/sine.csv")
	t1=$(best 1 "erident hysteresis --control I --threads 1 -o $tmp/sp1.model <$tmp/sine.csv")
	echo "hysteresis: Spencer fitted to mr-sine (185,594 records): ${t2} s on 2 threads, ${t1} s on 1: $(ratio "$t1" "$t2")x; e $(sed -n 's/^# e //p' "$tmp/sp.model")"
	if python3 -c 'import scipy' 2>/dev/null; then
		echo "hysteresis: SciPy is installed, but no SciPy fit is scripted here yet"
	else
		echo "hysteresis: SciPy not installed: no comparison with scipy.optimize.least_squares"
	fi
else
	echo "hysteresis: the mr-sine records are not here (../shared/data or ERKIT_DATA): the fit's timing skipped"
fi
