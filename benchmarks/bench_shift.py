"""Clutch-to-clutch shift throughput: one shift and a 10,000-shift quality map.

Run: ``python benchmarks/bench_shift.py [--quick] [--repeat R]``. Every time is
the median of >= 5 repeats after a warm-up, in one process (one core) unless it
says 2 processes. Prints

* one 1–2 upshift (:func:`simulate_shift`, 1.5 s simulated, sampled every
  0.5 ms) on the compiled kernel (numba; the first call compiles or loads
  it, outside the timing), target <= 5 ms (issue 13), beside the solve_ivp
  reference of the same shift and their largest difference (a process that
  has not loaded numba -- one shift from the command line -- runs the
  solve_ivp path: loading numba costs more than a few shifts);
* a 10,000-shift quality map (ramp time 25 × overlap 20 × throttle 20) by
  :func:`upshift_quality_map` on the compiled kernel (every scenario
  ``simulate_shift``'s RK45 hybrid run, figures of merit sampled every 2 ms),
  on one core and split over 2 worker processes, target <= 5 s on 2 cores;
  beside it the vectorized RK4 batch (4 ms steps, located events) on one
  core, one repeat;
* both maps cross-checked against one :func:`simulate_shift` on the solve_ivp
  reference per scenario on a random sample: largest differences of sync
  time, torque hole, friction energy, and the fault flags that agree.

``--quick`` shrinks the map to 1,000 shifts and the sample to 40;
``--one-shift`` times the one shift only.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse
import itertools
import time

import _bench
import numpy as np

TE, W0, RATIOS = 180.0, 418.9, (14.0, 8.4)
LEVELS = (3000.0, 3200.0, 4500.0)      # off hold, on torque phase, on inertia phase [N]
MODEL = {"road_torque": (66.0, 0.0, 0.0095), "shaft_stiffness": 10_000.0,
         "shaft_damping": 60.0}


def axes(quick):
    """Ramp-time, overlap-fraction and throttle axes of the map."""
    a, b, c = (10, 10, 10) if quick else (25, 20, 20)
    return np.linspace(0.08, 0.3, a), np.linspace(0.0, 1.2, b), np.linspace(0.4, 1.0, c)


def grid(quick):
    tr, fo, th = axes(quick)
    tr, fo, th = np.meshgrid(tr, fo, th, indexing="ij")
    return tr.ravel(), (fo * tr).ravel(), th.ravel()


def run_map(tr, ov, th, prepared=None, prepare_only=False, integrator="auto"):
    from drivetrain.dynamics.two_clutch_batch import upshift_quality_map

    if prepare_only:  # load the compiled kernel in the worker, untimed
        upshift_quality_map(tr[:2], ov[:2], th[:2], TE, W0, RATIOS, *LEVELS, **MODEL)
        return None
    return upshift_quality_map(tr, ov, th, TE, W0, RATIOS, *LEVELS, integrator=integrator,
                               **MODEL)[1]


def one_shift_rows(summ, rep):
    from drivetrain.dynamics import two_clutch
    from drivetrain.dynamics.shift_profiles import upshift_profiles
    from drivetrain.dynamics.two_clutch import simulate_shift

    p = upshift_profiles(0.1, 0.15, 0.15, *LEVELS)

    def one(integrator="auto"):
        return simulate_shift(TE, W0, RATIOS, p["clamp_off"], p["clamp_on"],
                              throttle=p["throttle"], integrator=integrator, **MODEL)

    kind = "compiled kernel" if two_clutch._kernel() is not None else "solve_ivp (no numba)"
    r = one()
    t = _bench.measure(one, repeat=rep, number=20)
    ref = one("solve_ivp")
    t_ref = _bench.measure(lambda: one("solve_ivp"), repeat=rep, number=1)
    dw = float(np.max(np.abs(r.engine_speed - ref.engine_speed)))
    print(f"one upshift ({kind}, compliant, 1.5 s): {t.ms()} (target <= 5 ms); "
          f"shift time {r.shift_time * 1e3:.3f} ms, torque hole {r.torque_hole:.4f}, "
          f"energy-balance error {r.energy_balance_error:.1e}, load average "
          f"{_bench.load_average()[0]:.1f}")
    print(f"the same shift on the solve_ivp reference: {t_ref.ms()}; largest engine-speed "
          f"difference {dw:.1e} rad/s, shift times {r.shift_time:.9f} / "
          f"{ref.shift_time:.9f} s")
    summ.add(f"one shift ({kind})", t.median * 1e3, "ms", "<= 5 ms", t.median <= 5e-3)
    summ.add("one shift (solve_ivp reference)", t_ref.median * 1e3, "ms")
    return t.median


def map_rows(summ, rep, quick, t_one):
    from drivetrain.dynamics.shift_profiles import upshift_profiles
    from drivetrain.dynamics.two_clutch import simulate_shift

    tr, ov, th = grid(quick)
    n = tr.size
    out = {}

    def serial():
        out["m"] = run_map(tr, ov, th)

    t_map = _bench.measure(serial, repeat=rep)
    c0 = time.process_time()
    serial()
    cpu = time.process_time() - c0  # this process's CPU time: the load left out
    m = out["m"]
    print(f"shift-quality map, {n:,} shifts (compiled kernel, one core): {t_map.ms()}, "
          f"{n / t_map.median:,.0f} shifts/s; {int(m.completed.sum())} completed, "
          f"{int(m.tie_up.sum())} tie-up, {int(m.flare.sum())} flare, "
          f"{int(m.backlash.sum())} backlash; largest energy-balance error "
          f"{np.nanmax(m.energy_balance_error):.1e}; one more run {cpu:.2f} s of CPU "
          f"time; load average {_bench.load_average()[0]:.1f}")
    summ.add(f"shift map {n:,} (1 core)", t_map.median, "s")
    summ.add(f"shift map {n:,} (1 core, CPU time)", cpu, "s")

    def serial_rk4():
        out["rk4"] = run_map(tr, ov, th, integrator="rk4")

    t_rk4 = _bench.measure(serial_rk4, repeat=1, warmup=0)
    print(f"the same map on the vectorized RK4 batch (4 ms, one core, one run): "
          f"{t_rk4.median:.2f} s, {n / t_rk4.median:,.0f} shifts/s (load average "
          f"{_bench.load_average()[0]:.1f})")
    summ.add(f"shift map {n:,} RK4 batch (1 core)", t_rk4.median, "s")

    shares = _bench.split(n, 2)
    cuts = np.cumsum([0, *shares])
    parts = [(tr[a:b], ov[a:b], th[a:b]) for a, b in itertools.pairwise(cuts)]
    with _bench.Workers(2) as pool:
        times = [pool.run(run_map, parts)[0] for _ in range(rep)]
    t2 = float(np.median(times))
    print(f"the same map split over 2 processes: {t2 * 1e3:.0f} ms median of {rep} "
          f"(target <= 5 s on 2 cores, load average {_bench.load_average()[0]:.1f})")
    summ.add(f"shift map {n:,} (2 processes)", t2, "s", "<= 5 s" if n >= 10_000 else "",
             (t2 <= 5.0) if n >= 10_000 else None)

    rng = np.random.default_rng(3)
    idx = rng.choice(n, size=40 if quick else 100, replace=False)
    keys = ("sync_time", "torque_hole", "friction_energy_on")
    worst = {name: dict.fromkeys(keys, 0.0) for name in ("m", "rk4")}
    agree = {"m": 0, "rk4": 0}
    for i in idx:
        p = upshift_profiles(0.1, tr[i], ov[i], *(v * th[i] for v in LEVELS))
        r = simulate_shift(TE * th[i], W0, RATIOS, p["clamp_off"], p["clamp_on"],
                           throttle=p["throttle"], integrator="solve_ivp", **MODEL)
        for name, mm in (("m", m), ("rk4", out["rk4"])):
            for k in keys:
                a, b = getattr(r, k), getattr(mm, k)[i]
                if np.isfinite(a) and np.isfinite(b):
                    worst[name][k] = max(worst[name][k], abs(a - b) / max(abs(a), 1e-9))
            same = all((f in r.faults) == bool(getattr(mm, f.replace("-", "_"))[i])
                       for f in ("tie-up", "flare", "backlash"))
            agree[name] += same and r.completed == bool(mm.completed[i])
    for name, label in (("m", "compiled map"), ("rk4", "RK4 batch")):
        print(f"{label} vs one solve_ivp run per scenario ({idx.size}): relative "
              "differences " + ", ".join(f"{k} {v:.1e}" for k, v in worst[name].items())
              + f"; same completion and faults in {agree[name]}/{idx.size}")
    print(f"one simulate_shift call per scenario (compiled, with its Python set-up) "
          f"would take {t_one * n:.0f} s for {n:,}")
    summ.add("  largest sync-time difference", worst["m"]["sync_time"], "", "", None,
             f"same faults {agree['m']}/{idx.size}")
    summ.add("  (RK4 batch)", worst["rk4"]["sync_time"], "", "", None,
             f"same faults {agree['rk4']}/{idx.size}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--one-shift", action="store_true", help="only the one-shift rows")
    a = ap.parse_args(argv)
    rep = max(a.repeat, 5)
    summ = _bench.Summary("bench_shift summary")
    t_one = one_shift_rows(summ, rep)
    if not a.one_shift:
        map_rows(summ, rep, a.quick, t_one)
    summ.print()


if __name__ == "__main__":
    main()
