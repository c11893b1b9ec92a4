"""Throughput of the closed-form ratio design (issue 2), measured honestly.

Designs lowest, highest and intermediate ratios of 100,000 random candidate
vehicles (6 gears) in one vectorized call (:func:`design_sweep`) for three
spacings, and compares, in the same run and the same process (one core),
with two references on samples of the same candidates: the one-design-at-a-
time workflow (:class:`GearRatioDesign`, 200 designs) and the same closed-form
sweep called one scalar design at a time (500 designs). Every time is the
median of >= 5 repeats after a warm-up (the previous version reported the best
of 5); the largest difference of the sweep from the workflow on the sample is
printed beside it. Target of issue 2: >= 1,000,000 designs/s on one core.

Run: ``python benchmarks/bench_ratio_design.py [--quick] [--repeat R]``
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse

import _bench
import numpy as np

from drivetrain.components import Road, Vehicle
from drivetrain.library import default_engine
from drivetrain.workflows.ratio_design import GearRatioDesign, design_sweep


def candidates(n, seed=0):
    """Random candidate vehicles (SI), one value per design."""
    rng = np.random.default_rng(seed)
    return dict(
        vehicle_mass=rng.uniform(800, 2200, n),
        wheel_radius=rng.uniform(0.27, 0.36, n),
        adhesion_coefficient=rng.uniform(0.6, 1.1, n),
        front_weight_fraction=rng.uniform(0.45, 0.65, n),
        cg_height_ratio=rng.uniform(0.18, 0.32, n),
        rolling_resistance_coefficient=rng.uniform(0.008, 0.02, n),
        aerodynamic_coefficient=rng.uniform(0.25, 0.5, n),
        driveline_efficiency=rng.uniform(0.85, 0.95, n),
    )


def engine_args():
    e = default_engine()
    return dict(engine_max_torque=e.max_torque, max_power=e.max_power,
                max_power_speed=e.max_power_speed)


def workflow_one(c, i, e=None):
    """The one-at-a-time workflow of candidate `i`: its overall ratios."""
    e = default_engine() if e is None else e
    v = Vehicle(
        mass=c["vehicle_mass"][i], wheel_radius=c["wheel_radius"][i],
        rolling_resistance_coefficient=c["rolling_resistance_coefficient"][i],
        aerodynamic_coefficient=c["aerodynamic_coefficient"][i],
        front_weight_fraction=c["front_weight_fraction"][i],
        cg_height_ratio=c["cg_height_ratio"][i],
        driveline_efficiency=c["driveline_efficiency"][i])
    return GearRatioDesign(v, e, Road(adhesion_coefficient=c["adhesion_coefficient"][i]),
                           number_of_gears=6).run().results.overall_ratios


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args(argv)
    rep = max(a.repeat, 5)
    n = 20_000 if a.quick else 100_000
    m_wf, m_loop = (50, 100) if a.quick else (200, 500)
    c = candidates(n)
    ea = engine_args()
    summ = _bench.Summary("bench_ratio_design summary (1 process = 1 core)")
    rates = {}
    for spacing in ("geometric", "progressive", "equal_dv"):
        out = {}

        def sweep(s=spacing, o=out):
            o["res"] = design_sweep(**ea, number_of_gears=6, spacing=s,
                                    progression_factor=0.95, **c)

        t = _bench.measure(sweep, repeat=rep)
        rates[spacing] = n / t.median
        print(f"{spacing:12s}: {n:,} designs in {t.ms()} -> {rates[spacing]:,.0f} "
              f"designs/s per core ({out['res'].feasible.mean():.1%} feasible)")
        summ.add(f"sweep {spacing}", rates[spacing], "designs/s", ">= 1,000,000",
                 rates[spacing] >= 1e6)
    e = default_engine()
    t_wf = _bench.measure(lambda: [workflow_one(c, i, e) for i in range(m_wf)],
                          repeat=rep).median / m_wf
    t_loop = _bench.measure(lambda: [design_sweep(
        **ea, number_of_gears=6, **{k: v[i] for k, v in c.items()})
        for i in range(m_loop)], repeat=rep).median / m_loop
    geo = design_sweep(**ea, number_of_gears=6, **c)
    diff = max(float(np.max(np.abs(workflow_one(c, i, e) / geo.overall_ratios[i] - 1)))
               for i in range(m_wf) if geo.feasible[i])
    t_vec = 1.0 / rates["geometric"]
    print(f"reference, GearRatioDesign one at a time ({m_wf} designs): "
          f"{1 / t_wf:,.0f} designs/s per core")
    print(f"reference, closed-form sweep in a scalar loop ({m_loop} designs): "
          f"{1 / t_loop:,.0f} designs/s per core")
    print(f"speed-up of the vectorized geometric sweep (same process, per core): "
          f"{t_wf / t_vec:,.0f}x against the workflow loop, {t_loop / t_vec:,.0f}x "
          f"against the scalar loop; largest relative ratio difference sweep vs "
          f"workflow {diff:.1e}")
    summ.add("reference GearRatioDesign loop", 1 / t_wf, "designs/s")
    summ.add("reference scalar sweep loop", 1 / t_loop, "designs/s")
    summ.add("speed-up vs workflow loop", t_wf / t_vec, "x")
    summ.add("speed-up vs scalar loop", t_loop / t_vec, "x")
    summ.add("largest rel. difference", diff, "", "<= 1e-9", diff <= 1e-9,
             "sweep vs workflow")
    summ.print()


if __name__ == "__main__":
    main()
