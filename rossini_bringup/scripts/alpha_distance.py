"""The trajectory scaling against the human-robot distance over one run (thesis Fig. 4.17, "Monitoring of the human
operator": the robot's speed scaling alpha falls as the operator comes closer). Shared by rossini_bringup/scripts/use_case_report.py
and test/check_schindler.py, so that the report shows what the test asserts.

A run directory holds run_recorder's execution.csv (one control cycle in ~decimation: t, alpha, ..., hold_reason) and
separation.csv (every RS4 frame: t, valid, stop, min_distance, ...). Each control cycle that had a trajectory
(hold_reason not "idle: ...") is paired with RS4's latest valid d_min at or before it (at most `max_age` s old)."""
import bisect
import csv
import math
import os


def _rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def pairs(run_dir, max_age=0.2):
    """[(t, alpha, d_min)] of the moving control cycles, d_min [m] from RS4's separation frames."""
    frames = [(float(r["t"]), float(r["min_distance"])) for r in _rows(os.path.join(run_dir, "separation.csv"))
              if r["valid"] == "1" and r["min_distance"] not in ("", "inf", "nan")]
    frames.sort()
    times = [f[0] for f in frames]
    out = []
    for r in _rows(os.path.join(run_dir, "execution.csv")):
        if r["hold_reason"].startswith("idle"):
            continue
        t = float(r["t"])
        i = bisect.bisect_right(times, t) - 1
        if i < 0 or t - times[i] > max_age:
            continue
        out.append((t, float(r["alpha"]), frames[i][1]))
    return out


def bins(samples, width=0.1, min_count=10):
    """[(lo, hi, n, mean alpha)] over d_min bins of `width` [m] with at least `min_count` cycles, nearest first."""
    groups = {}
    for _, a, d in samples:
        groups.setdefault(int(math.floor(d / width)), []).append(a)
    return [(k * width, (k + 1) * width, len(v), sum(v) / len(v)) for k, v in sorted(groups.items()) if len(v) >= min_count]


BAND_EDGES = (0.5, 1.0)  # [m] near: inside the RS4 rows' no-speed radius (about 0.53 m); far: beyond 1 m


def bands(samples, edges=BAND_EDGES):
    """[(lo, hi, n, mean alpha or None)] over the d_min bands [0, e1), [e1, e2), ..., [e_last, inf), nearest first:
    coarse enough that each mean is over many cycles (a 0.1 m bin's mean moves by 0.1 between runs)."""
    limits = (0.0,) + tuple(edges) + (math.inf,)
    out = []
    for lo, hi in zip(limits[:-1], limits[1:]):
        a = [s[1] for s in samples if lo <= s[2] < hi]
        out.append((lo, hi, len(a), sum(a) / len(a) if a else None))
    return out


def spearman(samples):
    """Spearman's rank correlation of d_min and alpha (ties get their mean rank); None for fewer than 3 samples."""
    if len(samples) < 3:
        return None

    def ranks(values):
        order = sorted(range(len(values)), key=lambda i: values[i])
        r = [0.0] * len(values)
        i = 0
        while i < len(order):
            j = i
            while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = (i + j) / 2.0
            i = j + 1
        return r

    ra, rd = ranks([s[1] for s in samples]), ranks([s[2] for s in samples])
    ma, md = sum(ra) / len(ra), sum(rd) / len(rd)
    cov = sum((x - ma) * (y - md) for x, y in zip(ra, rd))
    va = math.sqrt(sum((x - ma) ** 2 for x in ra))
    vd = math.sqrt(sum((y - md) ** 2 for y in rd))
    return None if va == 0 or vd == 0 else cov / (va * vd)
