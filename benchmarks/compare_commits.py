"""The same benchmark workloads from two source trees, side by side in one run.

Run: ``python benchmarks/compare_commits.py OLD NEW [--rounds R]
[--only NAME ...] [--quick]``, where OLD and NEW are source trees (a
checkout, or its ``src`` folder), e.g. a throwaway worktree of the commit
before a redesign::

    git worktree add /tmp/old8ea 8ea23d6
    python benchmarks/compare_commits.py /tmp/old8ea .

Each workload runs in a new subprocess with ``PYTHONPATH=<tree>/src`` (the
child checks that it imported that tree's ``drivetrain``), alternating old,
new, old, new, ... for R rounds (default 5). A child builds its inputs, makes
one untimed warm-up call and times the call (the median of a few calls; tiny
calls in a loop); the process start and the imports are in no figure except
the CLI row, which is the wall time of the whole ``python -m drivetrain design``
process. Each child also returns the sum and count of the finite numbers its
call produced; the summary prints how much the two trees' sums differ
(relative), so a ratio is never that of different work. The figure per
tree is the median over the rounds; new/old < 1 means the new tree is
faster. Issue 9 asks for the benchmarks of issues 2–6 within 10 % of the
old figures (ratio <= 1.10).

The workloads call only functions that exist with the same signature in both
trees (layer 1 and ``design_sweep``; each child reads the signature and a
mismatch is flagged beside the ratio): the batch performance engine on the quadratic
curve and on a 13-point table (``drivetrain.engine.table_torque_curve``), its
one-design call, the solve_ivp reference, the ratio-design sweep, the tooth
search, clutch sizing, the pedal/clamp and spring curves, one clutch launch,
the closed-form launch map and the batch engagement integrator.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse
import inspect
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RPM = 2.0 * 3.141592653589793 / 60.0


# -- workloads (run in the child, against whichever drivetrain it imported) -------
def _car():
    return dict(idle_speed=1000 * RPM, max_speed=6000 * RPM, vehicle_mass=1100.0,
                wheel_radius=0.3, rolling_resistance_coefficient=0.015,
                aerodynamic_coefficient=0.35, adhesion_coefficient=0.9,
                front_weight_fraction=0.58, cg_height_ratio=0.3,
                driveline_efficiency=0.9, engine_inertia=0.15, wheel_inertia=3.0,
                shift_time=0.5, launch_speed=3000 * RPM)


def _designs(n, seed=1):
    """Random 5-speed designs, ~10 % of them infeasible (tall on a grade, crawler)."""
    import numpy as np

    rng = np.random.default_rng(seed)
    lo, hi = rng.uniform(11.0, 18.0, n), rng.uniform(2.7, 3.7, n)
    base = np.geomspace(lo, hi, 5).T
    noise = rng.uniform(0.92, 1.08, (n, 5))
    noise[:, 0] = noise[:, -1] = 1.0
    d = -np.sort(-base * noise, axis=1)
    u = rng.random(n)
    slope = np.where(u < 0.05, np.arctan(0.25), 0.0)
    d[u < 0.05] *= 0.45
    crawl = (u >= 0.05) & (u < 0.10)
    d[crawl, 0] = 6.5 * d[crawl, 1]
    return d, slope


def _quadratic():
    from drivetrain.engine import polynomial_coefficients_from_rpm, polynomial_torque

    c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    return lambda w: polynomial_torque(w, c)


def _table():
    """13 knots of the Example 4.3.3 curve, 1000-6000 rpm, as a table curve."""
    import numpy as np

    from drivetrain.engine import table_torque_curve

    speeds = np.linspace(1000, 6000, 13) * RPM
    return table_torque_curve(speeds, _quadratic()(speeds)), tuple(speeds)


def w_perf_quadratic(quick):
    from drivetrain import performance

    d, slope = _designs(20_000 if quick else 100_000)
    tq, car = _quadratic(), _car()

    def call():
        return [performance.acceleration_performance(d[i:i + 8192], tq, **car,
                                                     slope=slope[i:i + 8192],
                                                     quadrature_order=3)
                for i in range(0, d.shape[0], 8192)]
    return call, 1, f"{d.shape[0]:,} designs"


def w_perf_table(quick):
    from drivetrain import performance

    d, slope = _designs(2_000 if quick else 10_000)
    (tq, breaks), car = _table(), _car()

    def call():
        return [performance.acceleration_performance(d[i:i + 8192], tq, **car,
                                                     slope=slope[i:i + 8192],
                                                     torque_breakpoints=breaks,
                                                     quadrature_order=3)
                for i in range(0, d.shape[0], 8192)]
    return call, 1, f"{d.shape[0]:,} designs"


def w_perf_one_call(quick):
    from drivetrain import performance

    d, _ = _designs(1)
    tq, car = _quadratic(), _car()
    return (lambda: performance.acceleration_performance(d, tq, **car)), 20, "1 design"


def w_perf_reference(quick):
    from drivetrain.performance_reference import simulate_acceleration

    d, _ = _designs(40)
    picks = [d[i] for i in range(40) if d[i, 0] < 20 and d[i, 0] > 9][:3]
    tq, car = _quadratic(), _car()

    def call():
        return [simulate_acceleration(n, tq, **car, rtol=1e-8, atol=1e-8).time_to_speed
                for n in picks]
    return call, 1, f"{len(picks)} designs"


def w_ratio_sweep(quick):
    import numpy as np

    from drivetrain.workflows.ratio_design import design_sweep

    n = 20_000 if quick else 100_000
    rng = np.random.default_rng(0)
    c = dict(vehicle_mass=rng.uniform(800, 2200, n),
             wheel_radius=rng.uniform(0.27, 0.36, n),
             adhesion_coefficient=rng.uniform(0.6, 1.1, n),
             front_weight_fraction=rng.uniform(0.45, 0.65, n),
             cg_height_ratio=rng.uniform(0.18, 0.32, n),
             rolling_resistance_coefficient=rng.uniform(0.008, 0.02, n),
             aerodynamic_coefficient=rng.uniform(0.25, 0.5, n),
             driveline_efficiency=rng.uniform(0.85, 0.95, n))
    return (lambda: design_sweep(engine_max_torque=111.7, max_power=54.7e3,
                                 max_power_speed=576.0, number_of_gears=6,
                                 spacing="progressive", progression_factor=0.95,
                                 **c)), 1, f"{n:,} designs"


def w_tooth_search(quick):
    import math

    from drivetrain.tooth_search import layshaft_tooth_search
    from drivetrain.units import DEG, MM

    modules = [(1.0 + 0.25 * i) * MM for i in range(21)]
    hi = 45 if quick else 60
    args = (12, hi, 0.065, math.inf, 0.02, 20 * DEG, 25 * DEG)
    return (lambda: layshaft_tooth_search([4.2, 2.5, 1.65, 1.25, 1.0, 0.82], modules,
                                          *args)), 1, f"6 gears, teeth 12-{hi}"


def w_clutch_design(quick):
    import numpy as np

    from drivetrain import clutch

    n = 100_000
    rng = np.random.default_rng(0)
    t, mu, r = rng.uniform(80, 400, n), rng.uniform(0.25, 0.45, n), rng.uniform(
        0.08, 0.15, n)
    return (lambda: clutch.design_clutch(t, mu, r, service_factor=1.3,
                                         max_pressure=0.3e6)), 3, f"{n:,} designs"


def w_pedal_clamp(quick):
    import numpy as np

    from drivetrain import clutch_linkage

    x = np.linspace(0, 0.13, 100_000)
    return (lambda: clutch_linkage.clamp_force_from_pedal_travel(
        x, 23.827, 3981.5, 0.83e-3, 3.0)), 20, "100,000 positions"


def w_spring_force(quick):
    import numpy as np

    from drivetrain import diaphragm_spring

    d = np.linspace(0, 6e-3, 100_000)
    return (lambda: diaphragm_spring.spring_force(d, 0.164, 0.1345, 2e-3, 2.75e-3,
                                                  207e9, 0.3)), 20, "100,000 deflections"


def _launch_parts(n_g=3.5):
    from drivetrain.dynamics.clutch_engagement import LoadModel
    from drivetrain.dynamics.inertia import driveline_inertia

    i_d = driveline_inertia(0.05, 0.1, 2.0, 1000.0, 0.3, n_g, 4.0)
    load = LoadModel.from_vehicle(1000.0, 0.3, n_g * 4.0, 0.02, 0.0, 0.0)
    return i_d, load


def w_launch_one(quick):
    from drivetrain.dynamics.clutch_engagement import simulate_engagement

    i_d, load = _launch_parts()
    return (lambda: simulate_engagement(
        0.25, i_d, lambda t, w: 60.0, lambda t: min(110.0 * t, 110.0), load,
        1000 * RPM, t_end=5.0, breakpoints=[1.0], stop_at_lockup=True)), 20, "1 launch"


def w_launch_map(quick):
    import numpy as np

    from drivetrain import engagement
    from drivetrain.dynamics.inertia import driveline_inertia

    tr = np.linspace(0.4, 2.5, 25)[:, None, None, None]
    te = np.linspace(40.0, 100.0, 10)[None, :, None, None]
    th = np.radians(np.linspace(0.0, 3.5, 8))[None, None, :, None]
    ng = np.array([3.5, 3.2, 3.0, 2.8, 2.6])[None, None, None, :]
    tr, te, th, ng = np.broadcast_arrays(tr, te, th, ng)
    i_d = driveline_inertia(0.05, 0.1, 2.0, 1000.0, 0.3, ng, 4.0)
    kw = 0.3 / (ng * 4.0)
    t_g = 1000.0 * 9.80665 * np.sin(th) * kw
    t_r = 0.02 * 1000.0 * 9.80665 * np.cos(th) * kw
    return (lambda: engagement.uniform_release_engagement(
        0.25, i_d, te, t_g + t_r, 110.0 / tr, 1500 * RPM, 110.0,
        rolling_torque=t_r)), 5, f"{tr.size:,} scenarios"


def w_engagement_batch(quick):
    import numpy as np

    from drivetrain.dynamics.batch import simulate_engagement_batch
    from drivetrain.dynamics.inertia import driveline_inertia

    n = 400 if quick else 2000
    rng = np.random.default_rng(3)
    tr = rng.uniform(0.4, 2.5, n)
    te = rng.uniform(60.0, 100.0, n)
    ng = rng.choice([3.5, 3.2, 3.0, 2.8, 2.6], n)
    th = np.radians(rng.uniform(-2.0, 8.0, n))
    i_d = driveline_inertia(0.05, 0.1, 2.0, 1000.0, 0.3, ng, 4.0)
    kw = 0.3 / (ng * 4.0)
    t_g = 1000.0 * 9.80665 * np.sin(th) * kw
    t_r = 0.02 * 1000.0 * 9.80665 * np.cos(th) * kw
    k = 110.0 / tr
    return (lambda: simulate_engagement_batch(
        0.25, i_d, te, lambda t, rows: np.minimum(k[rows] * t, 110.0), t_g, t_r,
        0.0, 1500 * RPM, t_end=tr + 3.0, stall_speed=400 * RPM, breakpoints=tr,
        stop_at_lockup=True)), 1, f"{n:,} scenarios"


WORKLOADS = {
    "perf_quadratic": (w_perf_quadratic, "performance.acceleration_performance"),
    "perf_table": (w_perf_table, "performance.acceleration_performance"),
    "perf_one_call": (w_perf_one_call, "performance.acceleration_performance"),
    "perf_reference": (w_perf_reference, "performance_reference.simulate_acceleration"),
    "ratio_sweep": (w_ratio_sweep, "workflows.ratio_design.design_sweep"),
    "tooth_search": (w_tooth_search, "tooth_search.layshaft_tooth_search"),
    "clutch_design": (w_clutch_design, "clutch.design_clutch"),
    "pedal_clamp": (w_pedal_clamp, "clutch_linkage.clamp_force_from_pedal_travel"),
    "spring_force": (w_spring_force, "diaphragm_spring.spring_force"),
    "launch_one": (w_launch_one, "dynamics.clutch_engagement.simulate_engagement"),
    "launch_map": (w_launch_map, "engagement.uniform_release_engagement"),
    "engagement_batch": (w_engagement_batch,
                         "dynamics.batch.simulate_engagement_batch"),
}


def _digest(obj, depth=0):
    """Sum and count of the finite numbers in a result (to check the same work)."""
    import dataclasses

    import numpy as np

    if depth > 4 or obj is None or isinstance(obj, (str, bytes)):
        return 0.0, 0
    if isinstance(obj, (int, float, np.number, np.ndarray)) and not isinstance(obj, bool):
        a = np.asarray(obj)
        if a.dtype.kind not in "fiu":
            return 0.0, 0
        a = a[np.isfinite(a)] if a.dtype.kind == "f" else a
        return float(np.sum(a, dtype=float)), int(a.size)
    if isinstance(obj, dict):
        items = list(obj.values())
    elif isinstance(obj, (list, tuple)):
        items = list(obj)
    elif dataclasses.is_dataclass(obj):
        items = [getattr(obj, f.name) for f in dataclasses.fields(obj)]
    elif hasattr(obj, "__dict__"):
        items = list(vars(obj).values())
    else:
        return 0.0, 0
    total, count = 0.0, 0
    for x in items:
        t, c = _digest(x, depth + 1)
        total, count = total + t, count + c
    return total, count


def _signature(path):
    import importlib

    mod, _, name = ("drivetrain." + path).rpartition(".")
    return str(inspect.signature(getattr(importlib.import_module(mod), name)))


def child(name, tree, quick):
    """Run workload `name` once (warm-up + timed calls); print JSON."""
    import drivetrain

    src = str(Path(tree).resolve())
    if not str(Path(drivetrain.__file__).resolve()).startswith(src):
        print(json.dumps({"error": f"imported {drivetrain.__file__}, not {src}"}))
        return
    make, func = WORKLOADS[name]
    call, number, size = make(quick)
    digest = _digest(call())                          # warm-up
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(number):
            call()
        times.append((time.perf_counter() - t0) / number)
    print(json.dumps({"seconds": statistics.median(times), "size": size,
                      "signature": _signature(func), "digest": digest}))


# -- parent ----------------------------------------------------------------------
def _src(tree):
    p = Path(tree).resolve()
    return p / "src" if (p / "src" / "drivetrain").is_dir() else p


def _run_child(name, src, quick):
    env = dict(os.environ, PYTHONPATH=str(src))
    argv = [sys.executable, __file__, "--child", name, str(src)] + (
        ["--quick"] if quick else [])
    out = subprocess.run(argv, env=env, capture_output=True, text=True)
    if out.returncode != 0:
        return {"error": (out.stderr.strip().splitlines() or ["?"])[-1]}
    return json.loads(out.stdout.strip().splitlines()[-1])


def _run_cli(src, tmp):
    env = dict(os.environ, PYTHONPATH=str(src), MPLBACKEND="Agg")
    argv = [sys.executable, "-m", "drivetrain", "design", "-o",
            str(Path(tmp) / "report.html")]
    t0 = time.perf_counter()
    out = subprocess.run(argv, env=env, capture_output=True, text=True, cwd=tmp)
    wall = time.perf_counter() - t0
    if out.returncode != 0:
        return {"error": (out.stderr.strip().splitlines() or ["?"])[-1]}
    return {"seconds": wall, "size": "whole process", "signature": "",
            "digest": (0.0, 0)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("old", nargs="?")
    ap.add_argument("new", nargs="?")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--only", nargs="*", help="workload names (default all + cli)")
    ap.add_argument("--quick", action="store_true", help="smaller inputs")
    ap.add_argument("--child", nargs=2, metavar=("NAME", "TREE"), help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child:
        child(a.child[0], a.child[1], a.quick)
        return 0
    if not (a.old and a.new):
        ap.error("give the OLD and NEW source trees")
    trees = {"old": _src(a.old), "new": _src(a.new)}
    names = a.only or [*WORKLOADS, "cli_design"]
    rounds = max(a.rounds, 1)
    la = os.getloadavg()
    print(f"compare_commits: old = {trees['old']}, new = {trees['new']}; {rounds} "
          f"rounds alternating old/new per workload; load average {la[0]:.2f} "
          f"{la[1]:.2f} {la[2]:.2f}")
    t_start = time.perf_counter()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            got = {"old": [], "new": []}
            info = {}
            for _ in range(rounds):
                for which in ("old", "new"):
                    r = (_run_cli(trees[which], tmp) if name == "cli_design"
                         else _run_child(name, trees[which], a.quick))
                    if "error" in r:
                        info[which] = r["error"]
                        continue
                    got[which].append(r["seconds"])
                    info.setdefault(which + "_sig", r["signature"])
                    info.setdefault(which + "_digest", r["digest"])
                    info["size"] = r["size"]
            if not got["old"] or not got["new"]:
                print(f"  {name}: not compared ({info.get('old') or info.get('new')})")
                continue
            same_sig = info.get("old_sig") == info.get("new_sig")
            (s_o, c_o), (s_n, c_n) = info["old_digest"], info["new_digest"]
            if c_o != c_n:
                same_work = f"{c_o} vs {c_n} numbers"
            else:
                rel = abs(s_n - s_o) / max(abs(s_o), 1e-300) if c_o else 0.0
                same_work = "-" if name == "cli_design" else f"{rel:.0e}"
            m_old, m_new = statistics.median(got["old"]), statistics.median(got["new"])
            rows.append((name, info.get("size", ""), m_old, m_new, same_sig, same_work,
                         max(got["old"]) / min(got["old"]) - 1,
                         max(got["new"]) / min(got["new"]) - 1))
            print(f"  {name:17s} old {m_old * 1e3:10.3f} ms  new {m_new * 1e3:10.3f} ms"
                  f"  new/old {m_new / m_old:5.2f}" + ("" if same_sig else
                                                       "  (signatures differ!)")
                  + f"  results: {same_work}")
    la = os.getloadavg()
    print(f"\n== compare_commits summary == ({rounds} rounds, medians; load average at "
          f"the end {la[0]:.2f} {la[1]:.2f} {la[2]:.2f}; total "
          f"{time.perf_counter() - t_start:.0f} s)")
    print(f"  {'workload':17s} {'size':>22s} {'old [ms]':>10s} {'new [ms]':>10s} "
          f"{'new/old':>7s} {'spread o/n':>11s}  within 10 %  results differ by")
    for name, size, m_old, m_new, same_sig, same_work, s_old, s_new in rows:
        r = m_new / m_old
        print(f"  {name:17s} {size:>22s} {m_old * 1e3:10.3f} {m_new * 1e3:10.3f} "
              f"{r:7.2f} {100 * s_old:4.0f}/{100 * s_new:<4.0f}%  "
              f"{'yes' if r <= 1.10 else 'NO':<11s}  "
              f"{same_work}" + ("" if same_sig else " (sig!)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
