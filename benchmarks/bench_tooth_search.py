"""Benchmark: full ranked tooth-number search of a 6-speed layshaft box.

Teeth 12–60 on every gear, modules 1.0–6.0 mm in 0.25 mm steps, helical 25°
with 20° normal pressure angle. The vectorized search examines every tooth
sum, every constant input pair and every pinion of every gear; a plain-Python
nested-loop reference does the same work on a reduced problem (teeth 12–40,
three gears) in the same run and the same process (one core), and both are
checked to agree there. Every time is the median of >= 5 repeats after a
warm-up (the reference loop included; the previous version timed it once).

Run: ``python benchmarks/bench_tooth_search.py [--quick] [--repeat R]``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse
import math

import _bench

from drivetrain.gear_teeth import maximum_gear_teeth
from drivetrain.tooth_search import layshaft_tooth_search
from drivetrain.units import DEG, MM

MODULES = [(1.0 + 0.25 * i) * MM for i in range(21)]
PHI, PSI = 20 * DEG, 25 * DEG


def _reference(ratios, lo, hi, tol, c_min):
    """Plain Python: best (centre distance, worst error) over the same space."""
    limit = {p: maximum_gear_teeth(p, PHI, PSI) for p in range(lo, hi + 1)}

    def ok(a, b):
        return lo <= a <= hi and lo <= b <= hi and max(a, b) <= limit[min(a, b)]

    best = None
    examined = 0
    for s in range(2 * lo, 2 * hi + 1):
        for p0 in range(lo, hi + 1):
            g0 = s - p0
            if not ok(p0, g0):
                examined += (hi - lo + 1) * len(ratios)
                continue
            worst = 0.0
            for r in ratios:
                e_best = math.inf
                for p in range(lo, hi + 1):
                    examined += 1
                    g = s - p
                    if ok(p, g):
                        e = abs(g0 * g / (p0 * p) / r - 1.0)
                        e_best = min(e_best, e)
                worst = max(worst, e_best)
            if worst > tol:
                continue
            for m in MODULES:
                c = m * s / (2 * math.cos(PSI))
                if c >= c_min and (best is None or (c, worst) < best):
                    best = (c, worst)
    return best, examined


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args(argv)
    rep = max(a.repeat, 5)
    ratios6 = [4.2, 2.5, 1.65, 1.25, 1.0, 0.82]  # 5th geared 1:1 through the layshaft
    hi6 = 45 if a.quick else 60
    args = (12, hi6, 0.065, math.inf, 0.02, PHI, PSI)
    out = {}
    t_full = _bench.measure(
        lambda: out.update(res=layshaft_tooth_search(ratios6, MODULES, *args)),
        repeat=rep)
    res = out["res"]
    n = res["examined"] // len(MODULES)
    print(f"6-speed layshaft box, teeth 12-{hi6}, 21 modules, helical 25/20 deg")
    print(f"  vectorized search: {t_full.ms()} for {n:,} tooth combinations "
          f"(tooth sum x input pinion x gear pinion x gear), each tried with "
          f"{len(MODULES)} modules: {n / t_full.median:,.0f} tooth combinations per "
          f"second per core")
    print(f"  admissible: {res['feasible_count']}, best centre distance "
          f"{res['centre_distance'][0] / MM:.2f} mm, worst ratio error "
          f"{100 * res['worst_ratio_error'][0]:.3f} %")

    small = [3.0, 1.6, 1.2]
    lo, hi, tol, c_min = 12, (32 if a.quick else 40), 0.02, 0.03
    t_ref = _bench.measure(lambda: out.update(ref=_reference(small, lo, hi, tol, c_min)),
                           repeat=rep)
    ref, n_ref = out["ref"]
    t_vec = _bench.measure(lambda: out.update(vec=layshaft_tooth_search(
        small, MODULES, lo, hi, c_min, math.inf, tol, PHI, PSI)), repeat=rep)
    vec = out["vec"]
    got = (float(vec["centre_distance"][0]), float(vec["worst_ratio_error"][0]))
    agree = abs(got[0] - ref[0]) < 1e-12 and abs(got[1] - ref[1]) < 1e-12
    print(f"reduced problem (teeth {lo}-{hi}, {len(small)} gears), same process:")
    print(f"  plain-Python nested loops: {t_ref.ms()}, "
          f"{n_ref / t_ref.median:,.0f} combinations per second")
    print(f"  vectorized:                {t_vec.ms()}, "
          f"{vec['examined'] / len(MODULES) / t_vec.median:,.0f} combinations per second")
    print(f"  speed-up {t_ref.median / t_vec.median:.0f}x per core; same best "
          f"candidate: {agree}")
    summ = _bench.Summary("bench_tooth_search summary (1 process = 1 core)")
    summ.add(f"6-speed search, teeth 12-{hi6}", t_full.median * 1e3, "ms")
    summ.add("  tooth combinations per second", n / t_full.median, "1/s")
    summ.add("reduced problem: speed-up vs loops", t_ref.median / t_vec.median, "x")
    summ.add("reduced problem: same best candidate", "yes" if agree else "NO", "", "same",
             agree)
    summ.print()


if __name__ == "__main__":
    main()
