"""Clutch engagement throughput: one launch, and a 10,000-scenario launch-quality map.

Run: ``python benchmarks/bench_engagement.py``. Prints

* the time of one launch simulation (hybrid solve_ivp driver, Example 4.5.4,
  to lock-up), target <= 2 ms, and of the full study with post-processing;
* the time of a 10,000-scenario launch-quality map (release time × engine
  torque × slope × gear), target <= 5 s, against a one-at-a-time solve_ivp
  reference on a random subset of the same scenarios (time extrapolated to
  10,000), with the largest lock-up-time difference between the two;
* a 10,000-scenario throttle launch map (Engine + part-throttle model,
  release time × throttle × slope × gear), which has no closed form, solved
  by the batch integrator (``drivetrain.dynamics.batch``), target <= 5 s,
  against the one-at-a-time solve_ivp reference (``method='loop'``, one
  ``ClutchEngagementStudy`` per scenario) on a random sample measured in the
  same run, with the largest differences between the two.
"""

from __future__ import annotations

import time

import numpy as np


def _best(fn, repeat=5, number=20):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def main():
    from drivetrain.book.ex_4_5_engagement import example_4_5_3_study
    from drivetrain.dynamics.clutch_engagement import LoadModel, simulate_engagement
    from drivetrain.units import DEG, RPM
    from drivetrain.workflows.engagement import (
        launch_quality_map,
        table_4_11_powertrain,
        table_4_11_vehicle,
    )

    study = example_4_5_3_study(torque_limit=True, stop_at_lockup=True)
    ie, i_d, load = study.engine_inertia, study.driveline_inertia, study.load

    def one_launch():
        simulate_engagement(ie, i_d, lambda t, w: 60.0,
                            lambda t: min(110.0 * t, 110.0), load, 1000 * RPM,
                            t_end=5.0, breakpoints=[1.0], stop_at_lockup=True)

    t_one = _best(one_launch)
    t_study = _best(lambda: example_4_5_3_study(torque_limit=True).run(), number=5)
    print(f"one launch (hybrid solve_ivp, to lock-up): {1e3 * t_one:.2f} ms "
          f"(target <= 2 ms)")
    print(f"one ClutchEngagementStudy.run() with histories to 2 s: "
          f"{1e3 * t_study:.2f} ms")

    # 10,000 scenarios: 25 release times × 10 torques × 8 slopes × 5 gears
    veh = table_4_11_vehicle()
    tr = np.linspace(0.4, 2.5, 25)[:, None, None, None]
    te = np.linspace(40.0, 100.0, 10)[None, :, None, None]
    th = (np.linspace(0.0, 3.5, 8) * DEG)[None, None, :, None]
    ng = np.array([3.5, 3.2, 3.0, 2.8, 2.6])[None, None, None, :]
    pt = table_4_11_powertrain()  # I_e 0.25, I_c 0.05, I_g 0.1 kg·m², n_f 4
    t0 = time.perf_counter()
    m = launch_quality_map(veh, pt, 1500 * RPM, 110.0, tr, te, th, ng)
    t_map = time.perf_counter() - t0
    n = m.lockup_time.size
    print(f"launch-quality map, {n} scenarios (closed form, vectorized): "
          f"{t_map:.4f} s, {n / t_map:,.0f} scenarios/s, "
          f"{m.feasible.sum()} feasible, {m.simulated.sum()} simulated")

    # reference: one solve_ivp hybrid run per scenario, on a random subset
    rng = np.random.default_rng(1)
    flat = rng.choice(n, size=300, replace=False)
    shape = m.lockup_time.shape
    worst = 0.0
    t0 = time.perf_counter()
    for f in flat:
        i = np.unravel_index(f, shape)
        t_r, t_e, slope, n_g = (float(m.release_time[i]), float(m.engine_torque[i]),
                                float(m.slope[i]), float(m.gear_ratio[i]))
        from drivetrain.dynamics.inertia import driveline_inertia

        i_d = driveline_inertia(0.05, 0.1, veh.wheel_inertia, veh.mass, veh.wheel_radius,
                                n_g, 4.0)
        load = LoadModel.from_vehicle(veh.mass, veh.wheel_radius, n_g * 4.0,
                                      veh.rolling_resistance_coefficient, 0.0, slope)
        k = 110.0 / t_r
        sol = simulate_engagement(0.25, i_d, lambda t, w, te_=t_e: te_,
                                  lambda t, k_=k: min(k_ * t, 110.0), load, 1500 * RPM,
                                  t_end=t_r + 10.0, breakpoints=[t_r],
                                  stop_at_lockup=True)
        if sol.stopped_by == "lockup" and m.feasible[i]:
            worst = max(worst, abs(sol.events[-1][0] / m.lockup_time[i] - 1.0))
    t_ref = (time.perf_counter() - t0) / flat.size * n
    print(f"reference, one solve_ivp per scenario: {t_ref:.2f} s for {n} "
          f"(extrapolated from {flat.size}); speed-up {t_ref / t_map:,.0f}x; "
          f"largest lock-up time difference {worst:.1e} (relative)")


def throttle_map(scenario="sudden", sample=200):
    """10,000 throttle scenarios by the batch integrator vs one solve_ivp study each."""
    from dataclasses import replace

    from drivetrain.library import default_engine
    from drivetrain.units import DEG, RPM
    from drivetrain.workflows.engagement import (
        simulated_launch_map,
        table_4_11_powertrain,
        table_4_11_vehicle,
    )

    veh = table_4_11_vehicle()
    pt = table_4_11_powertrain(replace(default_engine(), inertia=0.25))
    # 25 release times × 10 throttles × 8 slopes (incl. roll-back) × 5 gears
    tr = np.linspace(0.4, 2.5, 25)[:, None, None, None]
    th = np.linspace(0.2, 1.0, 10)[None, :, None, None]
    sl = (np.linspace(-2.0, 12.0, 8) * DEG)[None, None, :, None]
    ng = np.array([3.5, 3.2, 3.0, 2.8, 2.6])[None, None, None, :]
    args = (veh, pt, 1000 * RPM, 110.0)
    t0 = time.perf_counter()
    m = simulated_launch_map(*args, tr, th, sl, ng, throttle_scenario=scenario)
    t_map = time.perf_counter() - t0
    n = m.lockup_time.size
    stalls = int(np.char.startswith(m.reason, "engine stalls").sum())
    print(f"throttle launch map ({scenario!r}), {n} scenarios (batch RK4, 10 ms): "
          f"{t_map:.2f} s (target <= 5 s), {n / t_map:,.0f} scenarios/s, "
          f"{m.feasible.sum()} lock up, {stalls} stall; largest energy-balance error "
          f"{np.nanmax(m.energy_balance_error):.1e}")

    rng = np.random.default_rng(2)
    flat = rng.choice(n, size=sample, replace=False)
    idx = np.unravel_index(flat, m.lockup_time.shape)
    t0 = time.perf_counter()
    ref = simulated_launch_map(*args, m.release_time[idx], m.engine_torque[idx],
                               m.slope[idx], m.gear_ratio[idx],
                               throttle_scenario=scenario, method="loop")
    t_ref = (time.perf_counter() - t0) / sample * n
    same = int((ref.feasible == m.feasible[idx]).sum())
    ok = ref.feasible & m.feasible[idx]
    diffs = {k: float(np.max(np.abs(getattr(m, k)[idx][ok] / getattr(ref, k)[ok] - 1)))
             for k in ("lockup_time", "efficiency", "friction_loss", "lockup_shock",
                       "peak_jerk")}
    print(f"reference, one solve_ivp ClutchEngagementStudy per scenario: {t_ref:.1f} s "
          f"for {n} (extrapolated from {sample}: {1e3 * t_ref / n:.2f} ms each); "
          f"ratio {t_ref / t_map:.1f}x; same outcome in {same}/{sample}")
    print("largest relative differences batch vs reference: "
          + ", ".join(f"{k} {v:.1e}" for k, v in diffs.items()))


if __name__ == "__main__":
    main()
    throttle_map("sudden")
    throttle_map("exponential")
