# Sourced by bench.sh.  erfit on the 30 mr-sine records (185594 records,
# x, v, I -> f, degrees 11, 11, 4) against NumPy in the same run: lsq as
# chebvander3d + lstsq, Shepard as (5.9) vectorised over chunks of records
# then (5.8) by einsum.  NumPy runs on every 5th record (lsq) and every
# 20th (Shepard), and its time is scaled by 5 and 20 (both costs are
# linear in the records) and counts only the fit, not the reading.
# erfit's times are whole runs, reading the CSV included.
d=$top/../shared/data/mr-sine
[ -d "$d" ] || { echo "erfit: $d not found, skipped"; return 0; }
for f in "$d"/*.csv; do tail -n +2 "$f"; done | sed '1i t,x,v,f,I' \
    >"$tmp/sine.csv"
fit="erfit --vars x,v,I --degree 11,11,4"
el=$(best 3 "$fit < $tmp/sine.csv")
es=$(best 3 "$fit --method shepard --nodes 50,50,5 < $tmp/sine.csv")
e_lsq=$($fit <"$tmp/sine.csv" | awk '$2 == "e" { print $3 }')
e_shep=$($fit --method shepard --nodes 50,50,5 <"$tmp/sine.csv" |
    awk '$2 == "e" { print $3 }')
# memory of the streaming lsq fit (--bounds): the same for 4 times the
# records
b=$(awk -F, 'NR > 1 { for (i = 2; i <= 5; i++) {
	if (NR == 2 || $i < lo[i]) lo[i] = $i
	if (NR == 2 || $i > hi[i]) hi[i] = $i } }
    END { printf "%s:%s,%s:%s,%s:%s", lo[2], hi[2], lo[3], hi[3], lo[5],
	hi[5] }' "$tmp/sine.csv")
(cat "$tmp/sine.csv"; for i in 1 2 3; do tail -n +2 "$tmp/sine.csv"; done) \
    >"$tmp/sine4.csv"
rss() {
	/usr/bin/time -f %M sh -c "$1 > /dev/null" 2>&1 >/dev/null | tail -1
}
if [ -x /usr/bin/time ]; then
	m1=$(rss "$fit --bounds $b < $tmp/sine.csv")
	m4=$(rss "$fit --bounds $b < $tmp/sine4.csv")
	echo "erfit: lsq with --bounds: max RSS $m1 kB on 185594 records," \
	    "$m4 kB on 4 times as many"
fi
py=
for p in python3 /usr/bin/python3; do
	if "$p" -c 'import numpy' 2>/dev/null; then
		py=$p
		break
	fi
done
if [ -z "$py" ]; then
	echo "erfit: lsq ${el} s (e = $e_lsq), shepard ${es} s (e = $e_shep);" \
	    "NumPy not installed, no ratio"
	return 0
fi
cat >"$tmp/np_fit.py" <<'EOF'
import sys, time
import numpy as np
from numpy.polynomial import chebyshev as C
method, step = sys.argv[2], int(sys.argv[3])
d = np.loadtxt(sys.argv[1], delimiter=',', skiprows=1)[::step]
X, f = d[:, [1, 2, 4]], d[:, 3]
lo, hi = X.min(0), X.max(0)
U = (2 * X - hi - lo) / (hi - lo)
deg = [11, 11, 4]
t0 = time.perf_counter()
if method == 'lsq':
    A = C.chebvander3d(U[:, 0], U[:, 1], U[:, 2], deg)
    c = np.linalg.lstsq(A, f, rcond=None)[0]
else:
    nodes = [50, 50, 5]
    pts = [np.cos(np.pi * (np.arange(M) + 0.5) / M) for M in nodes]
    G = np.stack([g.ravel() for g in np.meshgrid(*pts, indexing='ij')], 1)
    num = np.zeros(len(G)); den = np.zeros(len(G))
    for k in range(0, len(U), 500):
        w = 1 / np.sum((G[:, None, :] - U[None, k:k + 500, :]) ** 8, axis=2)
        num += w @ f[k:k + 500]; den += w.sum(1)
    g = (num / den).reshape(nodes)
    T = [np.array([[np.cos(i * np.pi * (m + 0.5) / M) * (2 - (i == 0)) / M
        for m in range(M)] for i in range(n + 1)]) for M, n in zip(nodes, deg)]
    c = np.einsum('ip,jq,kr,pqr->ijk', T[0], T[1], T[2], g).ravel()
print(time.perf_counter() - t0)
EOF
nl=$("$py" "$tmp/np_fit.py" "$tmp/sine.csv" lsq 5 | awk '{ print $1 * 5 }')
ns=$("$py" "$tmp/np_fit.py" "$tmp/sine.csv" shepard 20 |
    awk '{ print $1 * 20 }')
echo "erfit: lsq 11,11,4 on 185594 records: erfit ${el} s (e = $e_lsq)," \
    "NumPy about ${nl} s (1/5 of the records, times 5): $(ratio "$nl" "$el")x"
echo "erfit: shepard 50,50,5 nodes: erfit ${es} s (e = $e_shep), NumPy" \
    "about ${ns} s (1/20 of the records, times 20): $(ratio "$ns" "$es")x"
