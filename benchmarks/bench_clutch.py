"""Dry-clutch throughput: 100,000-design sizing sweep and pedal → clamp-load maps.

Run: ``python benchmarks/bench_clutch.py [--quick] [--repeat R]``. Prints the
time of one vectorized call of :func:`drivetrain.clutch.design_clutch` over
100,000 (torque, μ, size-limit) designs, of
:func:`drivetrain.clutch_linkage.clamp_force_from_pedal_travel` over 100,000
pedal positions and of :func:`drivetrain.diaphragm_spring.spring_force` over
100,000 deflections, each against a plain Python loop of scalar calls on the
first 2,000 rows run in the same process (one core), with the largest
difference between the two. Both sides are the median of >= 5 repeats after a
warm-up (the previous version took the best of 3 for the vectorized call and a
single run of the loop).
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse

import _bench
import numpy as np


def cases(n, n_ref):
    """(name, vectorized call, scalar loop, pick) of each function."""
    from drivetrain import clutch, clutch_linkage, diaphragm_spring

    rng = np.random.default_rng(0)
    torque = rng.uniform(80, 400, n)
    mu = rng.uniform(0.25, 0.45, n)
    r_max = rng.uniform(0.08, 0.15, n)
    out = [(
        "design_clutch",
        lambda: clutch.design_clutch(torque, mu, r_max, service_factor=1.3,
                                     max_pressure=0.3e6),
        lambda: [clutch.design_clutch(torque[i], mu[i], r_max[i], service_factor=1.3,
                                      max_pressure=0.3e6).clamp_force
                 for i in range(n_ref)],
        lambda o: o.clamp_force)]
    x_p = np.linspace(0, 0.13, n)
    args = (23.827, 3981.5, 0.83e-3, 3.0)
    out.append((
        "clamp_force_from_pedal_travel",
        lambda: clutch_linkage.clamp_force_from_pedal_travel(x_p, *args),
        lambda: [clutch_linkage.clamp_force_from_pedal_travel(x_p[i], *args)
                 for i in range(n_ref)],
        lambda o: o))
    d = np.linspace(0, 6e-3, n)
    geo = (0.164, 0.1345, 2e-3, 2.75e-3, 207e9, 0.3)
    out.append((
        "spring_force",
        lambda: diaphragm_spring.spring_force(d, *geo),
        lambda: [diaphragm_spring.spring_force(d[i], *geo) for i in range(n_ref)],
        lambda o: o))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args(argv)
    rep = max(a.repeat, 5)
    n, n_ref = (20_000, 500) if a.quick else (100_000, 2_000)
    summ = _bench.Summary("bench_clutch summary (1 process = 1 core)")
    for name, vec, ref, pick in cases(n, n_ref):
        res = {}
        t_vec = _bench.measure(lambda v=vec, r=res: r.update(out=v()), repeat=rep)
        t_ref = _bench.measure(lambda f=ref, r=res: r.update(ref=f()), repeat=rep)
        t_ref_full = t_ref.median * n / n_ref
        # the reference loops walk the first n_ref rows of the same inputs
        diff = float(np.max(np.abs(np.asarray(pick(res["out"]))[:n_ref]
                                   - np.asarray(res["ref"]))))
        print(f"{name:30s} {n:,} rows: {t_vec.ms()} vectorized "
              f"({n / t_vec.median:,.0f} rows/s per core); scalar loop "
              f"{t_ref.median / n_ref * 1e6:.1f} µs per row -> {t_ref_full:.2f} s for "
              f"{n:,}; speed-up {t_ref_full / t_vec.median:,.0f}x; max diff {diff:.2e}")
        summ.add(f"{name}, vectorized", n / t_vec.median, "rows/s")
        summ.add(f"{name}, speed-up vs scalar loop", t_ref_full / t_vec.median, "x",
                 "", None, f"max diff {diff:.1e}")
    summ.print()


if __name__ == "__main__":
    main()
