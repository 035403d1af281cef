# Thin a reference CSV in place (see README.md): python thin_reference.py FILE.csv ...
"""Thin a reference CSV: drop rows that the straight line between their kept neighbours
reproduces within 1e-5 of each column's range (1/200 of the 2e-3 tube)."""
import csv, sys
import numpy as np
for f in sys.argv[1:]:
    rows = list(csv.reader(open(f)))
    head, data = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    t = data[:, 0]
    rng = np.ptp(data, axis=0); rng[rng == 0] = 1.0
    tol = 1e-5 * rng
    keep = [0]
    i = 1
    n = len(t)
    while i < n - 1:
        a = keep[-1]
        j = i + 1
        # can rows a+1..i be dropped with the chord a..j?
        if t[j] > t[a]:
            w = (t[a + 1:j] - t[a]) / (t[j] - t[a])
            chord = data[a] + w[:, None] * (data[j] - data[a])
            ok = np.all(np.abs(chord - data[a + 1:j]) <= tol) and t[i] != t[i - 1] and t[i] != t[i + 1]
        else:
            ok = False
        if not ok:
            keep.append(i)
        i += 1
    keep.append(n - 1)
    with open(f, "w", newline="") as fh:
        wr = csv.writer(fh, lineterminator="\n")
        wr.writerow(head)
        for k in keep:
            wr.writerow(rows[k + 1])
    print(f, n, len(keep))
