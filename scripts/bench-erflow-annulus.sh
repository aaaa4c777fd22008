# Sourced by bench.sh.  3e5 records of random lab-range annuli (ro 5-25 mm,
# gap 0.5-2 mm, half of them with a sliding inner wall) through erflow
# --geometry annulus, Bingham and Herschel-Bulkley (n = 0.6: one fluid per
# file, as a rheometer gives it), and the same records as Herschel-Bulkley
# slits, against erflow's Bingham slit of the same gap and width (the
# slit approximation a designer would use).  Each exact, every column.
command -v mawk >/dev/null || { echo "erflow annulus: mawk not installed, skipped"; return 0; }
mawk 'BEGIN { srand(3); print "Q,U,tau_y,eta,ri,ro,h,b"
	for (i = 0; i < 300000; i++) { ro = 0.005 + 0.02 * rand(); h = 0.0005 + 0.0015 * rand()
		printf "%.6g,%.6g,%.6g,%.4g,%.6g,%.6g,%.6g,%.6g\n",
		    (rand() < 0.8 ? 1 : -1) * 10 ^ (-7 + 4 * rand()),
		    (rand() < 0.5 ? 0 : (rand() - 0.5)),
		    10000 * rand(), 0.01 + 2 * rand(), ro - h, ro, h,
		    3.14159265 * (2 * ro - h) } }' >"$tmp/ann.csv"
s=$(best 3 "erflow <$tmp/ann.csv 2>/dev/null")
for m in "bingham annulus:--geometry annulus" \
    "herschel-bulkley annulus:--geometry annulus --fluid herschel-bulkley --map K=eta --n 0.6" \
    "herschel-bulkley slit:--fluid herschel-bulkley --map K=eta --n 0.6"; do
	name=${m%%:*}
	e=$(best 3 "erflow ${m#*:} <$tmp/ann.csv 2>/dev/null")
	echo "erflow: 3e5 $name records, exact: ${e} s ($(echo "$e" | awk '{ printf "%.0f", 3e5 / $1 }') records/s), the Bingham slit ${s} s: $(ratio "$e" "$s")x its time"
done
