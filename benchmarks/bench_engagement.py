"""Clutch engagement throughput: one launch and 10,000-scenario launch maps, honestly.

Run: ``python benchmarks/bench_engagement.py [--quick] [--repeat R]``. Every time
is the median of >= 5 repeats after a warm-up, in one process (one core); each
reference runs in the same process in the same run on a sample of the same
scenarios and is repeated as often. Prints

* one launch simulation (hybrid solve_ivp driver, Example 4.5.4, to lock-up),
  target <= 2 ms, and the full study with post-processing;
* a 10,000-scenario uniform-release launch-quality map (release time × engine
  torque × slope × gear; closed form, vectorized), target <= 5 s, against one
  solve_ivp hybrid run per scenario on 300 of them, with the largest lock-up-
  time difference;
* 10,000-scenario throttle launch maps (Engine + part-throttle model; no closed
  form) by the batch integrator (:mod:`drivetrain.dynamics.batch`), target
  <= 5 s, against one ``ClutchEngagementStudy`` (solve_ivp) per scenario
  (``method='loop'``) on 200 of them, with the largest differences.

``--quick`` shrinks the maps to 1,000 scenarios and the samples (< 60 s).
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse

import _bench
import numpy as np


def grid(quick):
    """Release-time, second-axis, slope and gear counts of a map."""
    return (10, 5, 4, 5) if quick else (25, 10, 8, 5)


def _target(n, seconds):
    """The 5 s target of a 10,000-scenario map (none for the --quick sizes)."""
    return ("<= 5 s", seconds <= 5.0) if n >= 10_000 else ("(10,000: <= 5 s)", None)


def one_launch_rows(summ, rep):
    from drivetrain.book.ex_4_5_engagement import example_4_5_3_study
    from drivetrain.dynamics.clutch_engagement import simulate_engagement
    from drivetrain.units import RPM

    study = example_4_5_3_study(torque_limit=True, stop_at_lockup=True)
    ie, i_d, load = study.engine_inertia, study.driveline_inertia, study.load

    def one_launch():
        simulate_engagement(ie, i_d, lambda t, w: 60.0,
                            lambda t: min(110.0 * t, 110.0), load, 1000 * RPM,
                            t_end=5.0, breakpoints=[1.0], stop_at_lockup=True)

    t_one = _bench.measure(one_launch, repeat=rep, number=20)
    t_study = _bench.measure(lambda: example_4_5_3_study(torque_limit=True).run(),
                             repeat=rep, number=5)
    print(f"one launch (hybrid solve_ivp, to lock-up): {t_one.ms()} (target <= 2 ms)")
    print(f"one ClutchEngagementStudy.run() with histories to 2 s: {t_study.ms()}")
    summ.add("one launch (solve_ivp)", t_one.median * 1e3, "ms", "<= 2 ms",
             t_one.median <= 2e-3)
    summ.add("one ClutchEngagementStudy.run()", t_study.median * 1e3, "ms")


def quality_map_rows(summ, rep, quick):
    from drivetrain.dynamics.clutch_engagement import LoadModel, simulate_engagement
    from drivetrain.dynamics.inertia import driveline_inertia
    from drivetrain.units import DEG, RPM
    from drivetrain.workflows.engagement import (
        launch_quality_map,
        table_4_11_powertrain,
        table_4_11_vehicle,
    )

    a, b, c, d = grid(quick)
    veh = table_4_11_vehicle()
    tr = np.linspace(0.4, 2.5, a)[:, None, None, None]
    te = np.linspace(40.0, 100.0, b)[None, :, None, None]
    th = (np.linspace(0.0, 3.5, c) * DEG)[None, None, :, None]
    ng = np.array([3.5, 3.2, 3.0, 2.8, 2.6])[:d][None, None, None, :]
    pt = table_4_11_powertrain()  # I_e 0.25, I_c 0.05, I_g 0.1 kg·m², n_f 4
    out = {}

    def run_map():
        out["m"] = launch_quality_map(veh, pt, 1500 * RPM, 110.0, tr, te, th, ng)

    t_map = _bench.measure(run_map, repeat=rep)
    m = out["m"]
    n = m.lockup_time.size
    print(f"launch-quality map, {n:,} scenarios (closed form, vectorized): "
          f"{t_map.ms()}, {n / t_map.median:,.0f} scenarios/s per core, "
          f"{m.feasible.sum()} feasible, {m.simulated.sum()} simulated")

    rng = np.random.default_rng(1)
    flat = rng.choice(n, size=60 if quick else 300, replace=False)
    shape = m.lockup_time.shape
    cases = []
    for f in flat:
        i = np.unravel_index(f, shape)
        t_r, t_e, slope, n_g = (float(m.release_time[i]), float(m.engine_torque[i]),
                                float(m.slope[i]), float(m.gear_ratio[i]))
        i_d = driveline_inertia(0.05, 0.1, veh.wheel_inertia, veh.mass, veh.wheel_radius,
                                n_g, 4.0)
        load = LoadModel.from_vehicle(veh.mass, veh.wheel_radius, n_g * 4.0,
                                      veh.rolling_resistance_coefficient, 0.0, slope)
        cases.append((i, t_r, t_e, i_d, load))

    def reference():
        sols = []
        for _, t_r, t_e, i_d, load in cases:
            k = 110.0 / t_r
            sols.append(simulate_engagement(
                0.25, i_d, lambda t, w, te_=t_e: te_,
                lambda t, k_=k: min(k_ * t, 110.0), load, 1500 * RPM,
                t_end=t_r + 10.0, breakpoints=[t_r], stop_at_lockup=True))
        out["sols"] = sols

    t_ref = _bench.measure(reference, repeat=rep).median / len(cases)
    worst = 0.0
    for (i, *_), sol in zip(cases, out["sols"], strict=True):
        if sol.stopped_by == "lockup" and m.feasible[i]:
            worst = max(worst, abs(sol.events[-1][0] / m.lockup_time[i] - 1.0))
    print(f"reference, one solve_ivp per scenario ({len(cases)} of them): "
          f"{t_ref * 1e3:.2f} ms each -> {t_ref * n:.2f} s for {n:,}; speed-up "
          f"{t_ref * n / t_map.median:,.0f}x per core; largest lock-up time "
          f"difference {worst:.1e} (relative)")
    summ.add(f"launch-quality map, {n:,} scenarios", t_map.median, "s",
             *_target(n, t_map.median))
    summ.add("  speed-up vs solve_ivp per scenario", t_ref * n / t_map.median, "x")
    summ.add("  largest lock-up time difference", worst, "")


def throttle_map_rows(summ, rep, quick, scenario):
    from dataclasses import replace

    from drivetrain.library import default_engine
    from drivetrain.units import DEG, RPM
    from drivetrain.workflows.engagement import (
        simulated_launch_map,
        table_4_11_powertrain,
        table_4_11_vehicle,
    )

    a, b, c, d = grid(quick)
    veh = table_4_11_vehicle()
    pt = table_4_11_powertrain(replace(default_engine(), inertia=0.25))
    tr = np.linspace(0.4, 2.5, a)[:, None, None, None]
    th = np.linspace(0.2, 1.0, b)[None, :, None, None]
    sl = (np.linspace(-2.0, 12.0, c) * DEG)[None, None, :, None]
    ng = np.array([3.5, 3.2, 3.0, 2.8, 2.6])[:d][None, None, None, :]
    args = (veh, pt, 1000 * RPM, 110.0)
    out = {}

    def run_map():
        out["m"] = simulated_launch_map(*args, tr, th, sl, ng, throttle_scenario=scenario)

    t_map = _bench.measure(run_map, repeat=rep)
    m = out["m"]
    n = m.lockup_time.size
    stalls = int(np.char.startswith(m.reason, "engine stalls").sum())
    print(f"throttle launch map ({scenario!r}), {n:,} scenarios (batch RK4, 10 ms): "
          f"{t_map.ms()} (target <= 5 s), {n / t_map.median:,.0f} scenarios/s per "
          f"core, {m.feasible.sum()} lock up, {stalls} stall; largest energy-balance "
          f"error {np.nanmax(m.energy_balance_error):.1e}")

    sample = 40 if quick else 200
    rng = np.random.default_rng(2)
    flat = rng.choice(n, size=sample, replace=False)
    idx = np.unravel_index(flat, m.lockup_time.shape)

    def reference():
        out["ref"] = simulated_launch_map(*args, m.release_time[idx],
                                          m.engine_torque[idx], m.slope[idx],
                                          m.gear_ratio[idx], throttle_scenario=scenario,
                                          method="loop")

    t_ref = _bench.measure(reference, repeat=rep).median / sample
    ref = out["ref"]
    same = int((ref.feasible == m.feasible[idx]).sum())
    ok = ref.feasible & m.feasible[idx]
    diffs = {k: float(np.max(np.abs(getattr(m, k)[idx][ok] / getattr(ref, k)[ok] - 1)))
             for k in ("lockup_time", "efficiency", "friction_loss", "lockup_shock",
                       "peak_jerk")}
    print(f"reference, one solve_ivp ClutchEngagementStudy per scenario ({sample}): "
          f"{t_ref * 1e3:.2f} ms each -> {t_ref * n:.1f} s for {n:,}; speed-up "
          f"{t_ref * n / t_map.median:.1f}x per core; same outcome in {same}/{sample}")
    print("largest relative differences batch vs reference: "
          + ", ".join(f"{k} {v:.1e}" for k, v in diffs.items()))
    summ.add(f"throttle map {scenario!r}, {n:,} scenarios", t_map.median, "s",
             *_target(n, t_map.median))
    summ.add("  speed-up vs solve_ivp per scenario", t_ref * n / t_map.median, "x")
    summ.add("  largest lock-up time difference", diffs["lockup_time"], "", "",
             None, f"same outcome {same}/{sample}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args(argv)
    rep = max(a.repeat, 5)
    summ = _bench.Summary("bench_engagement summary (1 process = 1 core)")
    one_launch_rows(summ, rep)
    quality_map_rows(summ, rep, a.quick)
    throttle_map_rows(summ, rep, a.quick, "sudden")
    throttle_map_rows(summ, rep, a.quick, "exponential")
    summ.print()


if __name__ == "__main__":
    main()
