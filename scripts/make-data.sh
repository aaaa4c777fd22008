#!/bin/sh
# Regenerate the sample records in data/ exactly, with erkit's own programs
# (bin/ must be built: make).  Every random number comes from a seeded
# generator written out here (erdamp --generate random's splitmix64 and the
# Park-Miller generator below), and every printed number is rounded by
# printf, so the files are byte for byte the same on every run and machine.
# Usage: sh scripts/make-data.sh [DIR]
#
# What the files are (all synthetic; the measured MR records stay in
# ../shared/data):
#   gap-sweep.csv            Figure 3.5's sweep of gaps and flows (make demo)
#   small-hH-EE-sine.csv     the dissertation's small device (one plunger,
#                            h = 0.96 or 2.38 mm), sinusoid of period 1.2 s
#                            with amplitude growing to 10 mm, at a constant
#                            field E kV/mm
#   small-hH-EE-random.csv   the same device, irregular motion
#   large-EE-sine.csv        the large device (9 plates) at the fields 0,
#                            0.6, 1.3, 1.9, 2.5, 3.2 kV/mm: sinusoid of
#                            period 4.1 s, amplitude growing to 80 mm
#   large-EE-random.csv      the same fields, irregular motion (for
#                            predictions, Figures 6.32-6.35)
#   flowcurves.csv           rheometer flow curves of the small device's
#                            fluid (Figure 6.2): stress against shear rate
#   duct-ramp.csv            the parameter-estimation experiment of
#   duct-ramp-noisy.csv      appendix B.3 (Figures B.7-B.10), without and
#                            with 1% Gaussian noise
#
# Device records: the motion from erdamp --generate, the force from erdamp's
# exact Bingham model (PHYSICS.md section 3), then two things a real test
# has and the Bingham model does not:
#   - pre-yield stiffness: below yield the fluid is a stiff solid, not a
#     rigid plug.  The yield part of the force, f_model - f0, is carried by
#     an elastic-perfectly-plastic element of stiffness K that slides at
#     |f_model - f0|:  g <- clamp(g + K dx, -G, G),  f = f0 + g.  So the
#     force turns over smoothly at each stroke reversal (over G/K of
#     displacement) and the force-velocity loop opens into a hysteresis,
#     as in the dissertation's Figures 6.6-6.11 and 6.22;
#   - Gaussian noise of standard deviation S on the force.
# Columns: t (s), x (m), v (m/s), E (kV/mm), f (N).
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$top/data}
PATH=$top/bin:$PATH
LC_ALL=C
export PATH LC_ALL
mkdir -p "$dir"

# Figure 3.5 of the dissertation: gaps of 1 to 5 mm for three flow rates,
# tau_y = 1 kPa, eta = 0.1 Pa s, b = 0.1 m, fixed walls.
awk 'BEGIN {
	print "# Gap sweep of Gavin (1994) Figure 3.5: P against h for three flows."
	print "# Units: Q m^3/s, h mm (read with --unit h=mm)."
	print "Q,h"
	split("1e-6 1e-5 1e-4", q, " ")
	for (k = 1; k <= 3; k++) {
		for (i = 0; i <= 40; i++)
			printf "%s,%.1f\n", q[k], 1 + i * 0.1
		if (k < 3) print ""
	}
}' >"$dir/gap-sweep.csv"

# The Park-Miller generator (exact in doubles) and Box-Muller, for awk.
RNG='function urand() { rng_s = (rng_s * 16807) % 2147483647
	return rng_s / 2147483647 }
function gauss() { return sqrt(-2 * log(urand())) * cos(6.283185307179586 * urand()) }'

# preyield K S SEED: the pre-yield element and the noise on erdamp's output
# (columns t, x, v, E, ..., f_model, f0), writing t, x, v, E, f.
preyield() {
	awk -F, -v K="$1" -v S="$2" -v seed="$3" "$RNG"'
	NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
		rng_s = seed; print "t,x,v,E,f"; next }
	{ x = $c["x"]; fm = $c["f_model"]; f0 = $c["f0"]
	  G = fm - f0; if (G < 0) G = -G
	  if ($c["v"] == 0 && NR > 2) G = Gprev
	  g += K * (x - xprev); if (g > G) g = G; if (g < -G) g = -G
	  xprev = x; Gprev = G
	  printf "%.6g,%.6g,%.6g,%s,%.5g\n", $c["t"], x, $c["v"], $c["E"],
		f0 + g + S * gauss() }'
}

# header FILE LINES...: the comment lines that say what a record is
header() {
	hfile=$1; shift
	for line; do printf '# %s\n' "$line"; done >"$hfile"
}

# device FILE WHAT GENERATE DEVICE K S: a synthetic test of a device at the
# field $E: the motion from erdamp --generate GENERATE (its options), the
# force from erdamp DEVICE (its options), then the pre-yield element K
# (N/m) and the noise S (N) seeded by $seed, which moves on; the header
# says all of it.
device() {
	header "$1" "Synthetic test of the $2." \
		"Made by scripts/make-data.sh: erdamp --generate $3," \
		"force from erdamp $4," \
		"pre-yield stiffness K = $5 N/m, Gaussian force noise $6 N (seed $seed)."
	erdamp --generate $3 --field "$E" | erdamp $4 | preyield $5 $6 $seed >>"$1"
	seed=$((seed + 1))
}

# The small device: one plunger (N = 1) of 12.7 mm, l = 50 mm, b = 150 mm,
# tau_y = 73.9 E^1.27 Pa, eta = 0.35 Pa s (PHYSICS.md section 3).
SMALL='--plates 1 --thick 12.7e-3 --l 0.05 --b 0.15 --eta 0.35 --alpha 73.9 --beta 1.27'
seed=11
for hE in 0.96:0 0.96:1.25 0.96:2.5 2.38:0 2.38:1.67 2.38:3.34; do
	h=${hE%:*} E=${hE#*:}
	device "$dir/small-h$h-E$E-sine.csv" \
		"small ER device of Gavin (1994): h = $h mm, E = $E kV/mm" \
		"sine --period 1.2 --amp 0.01 --duration 12 --rate 100" \
		"$SMALL --hi ${h}e-3" 1.5e5 1
done
for hE in 0.96:2.5 2.38:3.34; do
	h=${hE%:*} E=${hE#*:}
	device "$dir/small-h$h-E$E-random.csv" \
		"small ER device of Gavin (1994): h = $h mm, E = $E kV/mm, irregular motion" \
		"random --amp 0.008 --fmax 1.5 --duration 12 --rate 100 --seed $seed" \
		"$SMALL --hi ${h}e-3" 1.5e5 1
done

# The large device: 9 plates of 4.76 mm, 356 by 254 mm, gaps 0.78 mm inside
# and 1.17 mm outside, tau_y = 15.5 E^1.86 Pa, eta = 0.01 Pa s (the viscosity
# its measured loops imply; PHYSICS.md section 3).
LARGE='--plates 9 --thick 4.76e-3 --l 0.356 --b 0.254 --hi 0.78e-3 --ho 1.17e-3 --eta 0.01 --alpha 15.5 --beta 1.86'
for E in 0 0.6 1.3 1.9 2.5 3.2; do
	device "$dir/large-E$E-sine.csv" \
		"large ER device of Gavin (1994): E = $E kV/mm" \
		"sine --period 4.1 --amp 0.08 --duration 41 --rate 50" \
		"$LARGE" 1.5e6 10
	device "$dir/large-E$E-random.csv" \
		"large ER device of Gavin (1994): E = $E kV/mm, irregular motion" \
		"random --amp 0.05 --fmax 0.5 --duration 40 --rate 25 --seed $seed" \
		"$LARGE" 1.5e6 10
done

# Rheometer flow curves of the small device's fluid (Figure 6.2): 26 shear
# rates from 0.001 to 100 /s at 9 fields.  Above yield the Bingham law with
# tau_y = 73.9 E^1.27 Pa and eta = 0.35 Pa s; below about 0.001 /s the
# structure creeps, tau = tau_y (1 - exp(-rate/0.001 /s)) + eta rate, the
# low-rate visco-elastic region of section 6.2; 2% Gaussian noise.
f=$dir/flowcurves.csv
header "$f" "Synthetic rheometer flow curves of the small device's fluid of Gavin (1994), made by scripts/make-data.sh:" \
	"stress = 73.9 E^1.27 (1 - exp(-rate/0.001)) + 0.35 rate Pa, times (1 + 0.02 N(0,1)) (seed $seed)." \
	"Units: E kV/mm, rate 1/s, stress Pa."
awk -v seed=$seed "$RNG"'BEGIN { rng_s = seed; print "E,rate,stress"
	for (k = 0; k <= 8; k++) {
		E = k / 2; ty = E > 0 ? 73.9 * exp(1.27 * log(E)) : 0
		for (j = 0; j <= 25; j++) {
			r = 0.001 * 10 ^ (j / 5)
			s = (ty * (1 - exp(-r / 0.001)) + 0.35 * r) * (1 + 0.02 * gauss())
			printf "%g,%.4g,%.5g\n", E, r, s
		}
	}
}' >>"$f"
seed=$((seed + 1))

# Appendix B.3's experiment (Figures B.7-B.10): 1000 records of a mixed-mode
# damper, U = 0.1 sin(2 pi i/100) m/s, Q = b h U/(2 V) with V = 0.1, h = 1 mm,
# b = 0.1 m, the yield stress ramped from 1 kPa to 0, eta = 0.5 Pa s; dpdx
# from erflow (exact).  The noisy copy adds Gaussian noise of 1% of each
# signal's rms to U, Q and dpdx.
f=$dir/duct-ramp.csv
header "$f" "Appendix B.3 of Gavin (1994): U = 0.1 sin(2 pi i/100), Q = b h U/0.2, tau_y from 1 kPa to 0," \
	"dpdx from erflow --eta 0.5 --h 1e-3 --b 0.1 (made by scripts/make-data.sh)." \
	"Units: U m/s, Q m^3/s, tau_y Pa (the truth), dpdx Pa/m."
awk 'BEGIN { pi = atan2(0, -1); print "i,U,Q,tau_y"
	for (i = 1; i <= 1000; i++) {
		U = 0.1 * sin(2 * pi * i / 100)
		printf "%d,%.10g,%.10g,%.10g\n", i, U, 1e-4 * U / 0.2, 1000 * (1 - (i - 1) / 999)
	}
}' | erflow --eta 0.5 --h 1e-3 --b 0.1 -p 10 | cut -d, -f1-5 >>"$f"
g=$dir/duct-ramp-noisy.csv
header "$g" "Appendix B.3 of Gavin (1994), as duct-ramp.csv with Gaussian noise of 1% of each signal's rms" \
	"on U, Q and dpdx (seed $seed; made by scripts/make-data.sh).  tau_y is the truth, without noise."
grep -v '^#' "$f" | awk -F, -v seed=$seed "$RNG"'
	NR == 1 { next }
	{ n++; u[n] = $0; su += $2 * $2; sq += $3 * $3; sp += $5 * $5 }
	END { rng_s = seed; print "i,U,Q,tau_y,dpdx"
		su = 0.01 * sqrt(su / n); sq = 0.01 * sqrt(sq / n); sp = 0.01 * sqrt(sp / n)
		for (k = 1; k <= n; k++) {
			split(u[k], a, ",")
			printf "%s,%.6g,%.6g,%s,%.6g\n", a[1], a[2] + su * gauss(),
				a[3] + sq * gauss(), a[4], a[5] + sp * gauss()
		}
	}' >>"$g"
