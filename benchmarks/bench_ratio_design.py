"""Throughput of the closed-form ratio design (issue 2).

Designs lowest, highest and intermediate ratios of 100,000 random candidate
vehicles in one vectorized call (:func:`design_sweep`) and compares with the
straightforward one-design-at-a-time workflow (:class:`GearRatioDesign`) run on a
sample in the same process. Target: >= 1,000,000 designs/s on one core.

Run: ``python benchmarks/bench_ratio_design.py``
"""

from __future__ import annotations

import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np

from drivetrain.components import Road, Vehicle
from drivetrain.library import default_engine
from drivetrain.workflows.ratio_design import GearRatioDesign, design_sweep


def candidates(n, seed=0):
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


def main():
    e = default_engine()
    n = 100_000
    c = candidates(n)
    for spacing in ("geometric", "progressive", "equal_dv"):
        best = np.inf
        for _ in range(5):
            t0 = time.perf_counter()
            res = design_sweep(
                engine_max_torque=e.max_torque,
                max_power=e.max_power,
                max_power_speed=e.max_power_speed,
                number_of_gears=6,
                spacing=spacing,
                progression_factor=0.95,
                **c,
            )
            best = min(best, time.perf_counter() - t0)
        print(
            f"{spacing:12s}: {n} designs in {best * 1e3:7.2f} ms -> "
            f"{n / best:,.0f} designs/s ({res.feasible.mean():.1%} feasible)"
        )

    # reference: the one-at-a-time workflow on a sample
    m = 200
    t0 = time.perf_counter()
    for i in range(m):
        v = Vehicle(
            mass=c["vehicle_mass"][i],
            wheel_radius=c["wheel_radius"][i],
            rolling_resistance_coefficient=c["rolling_resistance_coefficient"][i],
            aerodynamic_coefficient=c["aerodynamic_coefficient"][i],
            front_weight_fraction=c["front_weight_fraction"][i],
            cg_height_ratio=c["cg_height_ratio"][i],
            driveline_efficiency=c["driveline_efficiency"][i],
        )
        GearRatioDesign(
            v,
            e,
            Road(adhesion_coefficient=c["adhesion_coefficient"][i]),
            number_of_gears=6,
        ).run()
    t_ref = (time.perf_counter() - t0) / m
    # second reference: the same closed-form sweep called one scalar design at a time
    t0 = time.perf_counter()
    for i in range(2000):
        design_sweep(
            engine_max_torque=e.max_torque,
            max_power=e.max_power,
            max_power_speed=e.max_power_speed,
            number_of_gears=6,
            **{k: v[i] for k, v in c.items()},
        )
    t_loop = (time.perf_counter() - t0) / 2000
    t0 = time.perf_counter()
    design_sweep(
        engine_max_torque=e.max_torque,
        max_power=e.max_power,
        max_power_speed=e.max_power_speed,
        number_of_gears=6,
        **c,
    )
    t_vec = (time.perf_counter() - t0) / n
    print(f"reference (GearRatioDesign one at a time): {1 / t_ref:,.0f} designs/s")
    print(f"reference (closed-form sweep, scalar loop): {1 / t_loop:,.0f} designs/s")
    print(
        f"speed-up of the vectorized sweep: {t_ref / t_vec:,.0f}x against the "
        f"workflow loop, {t_loop / t_vec:,.0f}x against the scalar loop"
    )


if __name__ == "__main__":
    main()
