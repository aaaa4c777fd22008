# Sourced by bench.sh.  The four Dyke et al. (1996) cases (none, off, on,
# clipped-optimal) of ercontrol on the 0.01 s El Centro record played 5
# times faster, against an independent awk RK4 of the passive-off case
# alone (CONTROL.md's equations written again, fixed h = 1e-4 s), timed in
# the same run; their peak x3 and f are printed side by side.
R=$top/../shared/data/ground-motion/elcentro-1940-ns-0.01s.csv
if ! test -f "$R"; then echo "ercontrol: $R missing, skipped"; return 0; fi
AWK=$(command -v mawk || command -v awk)
cat >"$tmp/dyke.awk" <<'X'
# 3-story Dyke model, Spencer damper at 0 V on story 1, RK4 at h = 1e-4 s
function rates(s, ag,   x1, x2, x3, v1, v2, v3, z, y, yd, w, az) {
	x1 = s[1]; x2 = s[2]; x3 = s[3]; v1 = s[4]; v2 = s[5]; v3 = s[6]
	z = s[7]; y = s[8]
	yd = (14000 * z + 2100 * v1 + 4690 * (x1 - y)) / 30400
	w = v1 - yd; az = z < 0 ? -z : z
	d[7] = -3.63e6 * (w < 0 ? -w : w) * z * az - 3.63e6 * w * z * z + 301 * w
	d[8] = yd
	F = 28300 * yd + 500 * x1
	d[1] = v1; d[2] = v2; d[3] = v3
	d[4] = (-(175 * v1 - 50 * v2) - (12e5 * x1 - 6.84e5 * x2) - F) / 98.3 - ag
	d[5] = (-(-50 * v1 + 100 * v2 - 50 * v3) - (-6.84e5 * x1 + 13.7e5 * x2 - 6.84e5 * x3)) / 98.3 - ag
	d[6] = (-(-50 * v2 + 50 * v3) - (-6.84e5 * x2 + 6.84e5 * x3)) / 98.3 - ag
}
BEGIN { FS = ","; h = 1e-4; for (i = 1; i <= 8; i++) s[i] = 0 }
NR == 2 { t0 = $1 * 0.2; a0 = $2; next }
NR > 2 {
	t1 = $1 * 0.2; a1 = $2; n = int((t1 - t0) / h + 0.5); hs = (t1 - t0) / n
	for (k = 0; k < n; k++) {
		ta = a0 + (a1 - a0) * k / n; tm = a0 + (a1 - a0) * (k + 0.5) / n
		tb = a0 + (a1 - a0) * (k + 1) / n
		rates(s, ta); for (i = 1; i <= 8; i++) { k1[i] = d[i]; u[i] = s[i] + hs / 2 * d[i] }
		rates(u, tm); for (i = 1; i <= 8; i++) { k2[i] = d[i]; u[i] = s[i] + hs / 2 * d[i] }
		rates(u, tm); for (i = 1; i <= 8; i++) { k3[i] = d[i]; u[i] = s[i] + hs * d[i] }
		rates(u, tb)
		for (i = 1; i <= 8; i++) s[i] += hs / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + d[i])
	}
	rates(s, a1)
	x = s[3] < 0 ? -s[3] : s[3]; if (x > px) px = x
	f = F < 0 ? -F : F; if (f > pf) pf = f
	t0 = t1; a0 = a1
}
END { printf "%.4g %.4g\n", px * 100, pf }
X
a=$(best 1 "$AWK -f $tmp/dyke.awk $R")
e=$(best 3 "for l in none off on clipped-optimal; do ercontrol --preset dyke1996 --time-scale 0.2 --control \$l --summary <$R; done")
av=$($AWK -f "$tmp/dyke.awk" "$R")
ev=$(ercontrol --preset dyke1996 --time-scale 0.2 --control off --summary <"$R" |
    awk -F, '$1 == "x3" { x = $2 * 100 } $1 == "f1" { f = $2 } END { printf "%.4g %.4g", x, f }')
echo "ercontrol: Dyke 1996 none, off, on, clipped-optimal together ${e} s; $(basename "$AWK") RK4 of passive-off alone (h 1e-4) ${a} s: ercontrol is $(ratio "$a" "$e")x; passive-off peak x3 (cm), f (N): ercontrol $ev, awk $av"
