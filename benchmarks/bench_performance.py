"""Full-throttle performance throughput, measured honestly (issue 10).

Run: ``python benchmarks/bench_performance.py [--quick] [--processes P]
[--designs N] [--table-designs N] [--sample S] [--repeat R]``.
``--quick`` uses small sizes (well under 60 s); without it the batch runs
1,000,000 designs per repeat on the quadratic curve and 100,000 on the table.

What runs
---------
The batch engine :func:`drivetrain.performance.acceleration_performance`
computes 0–100 km/h, the 80–120 km/h kick-down and 0–400 m (time and exit
speed) together, in chunks of 8192 designs, Gauss–Legendre order 4 (the
defaults of ``PerformanceStudy.batch``), for two engines in the same 1100 kg
car (front drive, μ 0.9, launch at 3000 rpm, 0.5 s shifts):

* ``quadratic`` -- the chapter's Example 4.3.3 engine (library
  ``example_4_3_3``): a quadratic torque curve, so the closed form runs;
  with numba, its segments and events run in the compiled per-design
  closed-form driver (``performance._kernels_cf.run_cf_designs``), and the
  same designs are also timed on the pure-numpy path in the same process;
* ``table`` -- a real 13-point torque table (``Engine.from_table``): the
  measured Geo Metro 1.0 L full-load shape fitted through the data-sheet
  peaks of a shipped car of similar size, eurosegment row 8183 (1.15 L
  petrol, 55 kW at 5500 rpm, 107 N·m at 4250 rpm; shape and assumptions in
  :func:`_bench.full_load_table`): the quadrature path with 13 breakpoints;
  with numba, its segments and events run in the compiled per-design driver
  (``performance._kernels_run.run_designs``), and the same designs are also
  timed on the pure-numpy path (``DRIVETRAIN_NUMBA=0``) in the same process.

The designs are random 5- and 6-speed ratio sets (half each: lowest overall
ratio 11–18, highest 2.7–3.7, steps perturbed ±8 %), of which about 10 % are
infeasible so that the fallback paths run: 5 % are tall sets (all ratios
×0.45) on a 25 % grade that cannot launch (reason 1), 5 % have a crawler
first gear 6.5× the second, after which the engine falls below idle
(reason 2); a few percent more end at a balance speed below the upshift
speed (reason 4, the graded-mesh path).

Every time is the median of >= 5 repeats after a garbage collection of what
the earlier phases left and a warm-up (``_bench.measure``). The batch runs in
1 process (the main process) and in P worker processes started together;
the P-process rate is all designs over the slowest worker's time, and the
per-core figure divides it by P. The one-design-at-a-time, event-driven
``solve_ivp`` reference (:mod:`drivetrain.performance_reference`, 0–100 + 400 m
run and 80–120 run, rtol = atol = 1e-8) runs in the same process on a
stratified sample of the same designs (its per-design time weighted by the
share of normal, tall and crawler designs in the mix), and in the same P
workers; speed-ups are per core (1 process against 1 process, P against P).
Start-up (interpreter and imports, worker start, the first call) is
reported separately and is in no rate. The peak memory of one unchunked
call is measured in a fresh child process, after a warm-up call that loads
numba and the kernels (about 90 MB of RSS, once per process). Tests never run this script.
The one-design rows run in this process after the batches, i.e. with numba
loaded: a call of fewer than ``performance._fast.MIN_DESIGNS`` designs in a
process that has not loaded numba takes the numpy path (loading numba and the
cached kernels costs ~0.5 s, more than one design saves), which is what
``drivetrain design`` does.

Targets (issue 10): table ≥ 1 M designs/s on 2 cores and ≥ 0.5 M/s per core;
quadratic ≥ 2 M designs/s on 2 cores; one design with its full time history
(``PerformanceStudy.run()``) ≤ 1 ms, measures only ≤ 0.3 ms; one unchunked
call of 1 M designs ≤ 300 MB above its inputs; batch vs reference within
2e-3 (the tolerance of ``tests/test_performance_reference.py``).
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse
import subprocess
import sys
import time

import _bench
import numpy as np

from drivetrain import library, performance
from drivetrain.components import Engine
from drivetrain.performance import _fast
from drivetrain.performance_reference import simulate_acceleration, simulate_passing
from drivetrain.units import RPM

#: the car of the batch runs (no engine: see ENGINES)
CAR = dict(vehicle_mass=1100.0, wheel_radius=0.3, rolling_resistance_coefficient=0.015,
           aerodynamic_coefficient=0.35, adhesion_coefficient=0.9,
           front_weight_fraction=0.58, cg_height_ratio=0.3, driveline_efficiency=0.9,
           engine_inertia=0.15, wheel_inertia=3.0)
RUN = dict(shift_time=0.5, launch_speed=3000 * RPM)
ORDER, CHUNK = 4, 8192
#: data-sheet peaks of eurosegment row 8183 (an A-segment 1.15 L petrol)
TABLE_PEAKS = dict(max_power=55e3, max_power_speed=5500 * RPM, max_torque=107.0,
                   max_torque_speed=4250 * RPM)
#: share of each kind of design in the mix
KINDS = {"normal": 0.90, "tall on a 25 % grade": 0.05, "crawler first gear": 0.05}
TALL_GRADE = np.arctan(0.25)


def _engines():
    quad = library.default_engine()                      # Example 4.3.3
    speeds, torques = _bench.full_load_table(**TABLE_PEAKS)
    table = Engine.from_table(speeds, torques, inertia=CAR["engine_inertia"],
                              name="13-point table (row 8183 peaks, Geo Metro shape)")
    return {"quadratic": quad, "table": table}


ENGINES = _engines()


def engine_kw(name):
    """Keyword arguments of the layer-1 functions for engine `name`."""
    e = ENGINES[name]
    breaks = () if e.table_speed is None else tuple(e.table_speed)
    return dict(torque_curve=e.torque, idle_speed=e.idle_speed, max_speed=e.max_speed,
                torque_breakpoints=breaks)


def designs(n, gears, rng):
    """`n` random `gears`-speed designs: (ratios (n, gears), slope (n,), kind (n,))."""
    lo = rng.uniform(11.0, 18.0, n)
    hi = rng.uniform(2.7, 3.7, n)
    base = np.geomspace(lo, hi, gears).T
    noise = rng.uniform(0.92, 1.08, (n, gears))
    noise[:, 0] = noise[:, -1] = 1.0
    ratios = -np.sort(-base * noise, axis=1)
    u = rng.random(n)
    kind = np.zeros(n, dtype=np.int8)
    slope = np.zeros(n)
    tall = u < KINDS["tall on a 25 % grade"]
    crawl = ~tall & (u < KINDS["tall on a 25 % grade"] + KINDS["crawler first gear"])
    ratios[tall] *= 0.45
    slope[tall] = TALL_GRADE
    ratios[crawl, 0] = 6.5 * ratios[crawl, 1]
    kind[tall], kind[crawl] = 1, 2
    return ratios, slope, kind


def mixture(n, seed):
    """Half 5-speed, half 6-speed designs: [(ratios, slope, kind), ...]."""
    rng = np.random.default_rng(seed)
    n5 = n // 2
    return [designs(n5, 5, rng), designs(n - n5, 6, rng)]


def run_batch(engine, groups):
    """All designs of `groups`, chunk by chunk; the reason codes per design."""
    kw = engine_kw(engine)
    reasons = []
    for ratios, slope, _ in groups:
        for i in range(0, ratios.shape[0], CHUNK):
            m = performance.acceleration_performance(
                ratios[i:i + CHUNK], **CAR, **kw, **RUN, slope=slope[i:i + CHUNK],
                quadrature_order=ORDER)
            reasons.append(m.reason)
    return np.concatenate(reasons)


def batch_task(engine, n, seed, prepare_only=False, prepared=None):
    """Worker task: generate its designs (untimed), then evaluate them."""
    if prepare_only:
        groups = mixture(n, seed)
        run_batch(engine, [(g[0][:64], g[1][:64], g[2][:64]) for g in groups])  # warm
        return groups
    return np.bincount(run_batch(engine, prepared), minlength=6)


# -- the reference ---------------------------------------------------------------
def sample(n_sample, seed):
    """A stratified sample of the mix: normal designs, one tall, one crawler."""
    groups = mixture(4000, seed)
    picks = []
    n_fall = 2 if n_sample >= 3 else 0
    for kind in range(3):
        want = n_sample - n_fall if kind == 0 else (1 if n_fall else 0)
        for g in range(want):
            ratios, slope, kinds = groups[g % 2]
            i = np.flatnonzero(kinds == kind)[g // 2]
            picks.append((ratios[i], float(slope[i]), kind))
    return picks


def passing_gear(engine, ratios, slope):
    """The batch engine's kick-down gear (0-based, -1 if none): the reference's."""
    m = performance.acceleration_performance(ratios, **CAR, **engine_kw(engine), **RUN,
                                             slope=slope)
    return int(m.passing_gear[0]) - 1


def reference_one(engine, ratios, slope, gear):
    """The solve_ivp reference of one design: (t 0–100, t 80–120, t 400 m, v 400 m)."""
    kw = engine_kw(engine)
    kw.pop("torque_breakpoints")
    run = simulate_acceleration(ratios, **CAR, **kw, **RUN, slope=slope, rtol=1e-8,
                                atol=1e-8)
    t_pass = (simulate_passing(ratios[gear], **CAR, **kw, slope=slope, rtol=1e-8,
                               atol=1e-8) if gear >= 0 else np.inf)
    return (run.time_to_speed, t_pass, run.time_to_distance, run.distance_exit_speed)


def reference_pass(engine, picks):
    """Run the reference on `picks`; (weighted time per design [s], results)."""
    gears = [passing_gear(engine, r, s) for r, s, _ in picks]     # untimed
    per_kind = {k: [] for k in range(3)}
    out = []
    for (ratios, slope, kind), gear in zip(picks, gears, strict=True):
        t0 = time.perf_counter()
        out.append(reference_one(engine, ratios, slope, gear))
        per_kind[kind].append(time.perf_counter() - t0)
    shares = list(KINDS.values())
    t = sum(shares[k] * np.mean(v) for k, v in per_kind.items() if v)
    t /= sum(shares[k] for k, v in per_kind.items() if v)
    return t, out


def reference_task(engine, picks, repeat, prepare_only=False, prepared=None):
    """Worker task: the reference on the sample, `repeat` times; median per design."""
    if prepare_only:
        ratios, slope, _ = picks[0]
        reference_one(engine, ratios, slope, passing_gear(engine, ratios, slope))
        return None
    return float(np.median([reference_pass(engine, picks)[0] for _ in range(repeat)]))


def largest_difference(engine, picks, refs):
    """Largest relative difference batch vs reference on the sample, and agreement."""
    kw = engine_kw(engine)
    worst, same = 0.0, 0
    for (ratios, slope, _), ref in zip(picks, refs, strict=True):
        m = performance.acceleration_performance(ratios, **CAR, **kw, **RUN, slope=slope,
                                                 quadrature_order=ORDER)
        got = (m.time_to_speed[0], m.passing_time[0], m.time_to_distance[0],
               m.distance_exit_speed[0])
        agree = True
        for a, b in zip(got, ref, strict=True):
            if np.isfinite(a) != np.isfinite(b):
                agree = False
            elif np.isfinite(b) and b != 0:
                worst = max(worst, abs(a / b - 1.0))
        same += agree
    return worst, same


# -- memory, floors, start-up ----------------------------------------------------
def memory_case(engine, n):
    """(call, input bytes) of one unchunked call of `n` designs (child process)."""
    rng = np.random.default_rng(7)
    ratios, slope, _ = designs(n, 6, rng)
    kw = engine_kw(engine)

    def call():
        performance.acceleration_performance(ratios, **CAR, **kw, **RUN, slope=slope,
                                             quadrature_order=ORDER)

    # the warm-up runs >= MIN_DESIGNS designs, so that it loads numba and the
    # kernels (~90 MB of RSS, once per process) before the measured call, as a
    # long-running process has (a call of fewer designs takes the numpy path)
    warm = max(8, _fast.MIN_DESIGNS)
    call.warmup = lambda: performance.acceleration_performance(
        ratios[:warm], **CAR, **kw, **RUN, slope=slope[:warm], quadrature_order=ORDER)
    return call, ratios.nbytes + slope.nbytes


def study(engine):
    """PerformanceStudy of the Example 4.3.1 car, its designed gearbox and `engine`."""
    from drivetrain.components import Powertrain, ShiftLogic
    from drivetrain.workflows import GearRatioDesign, PerformanceStudy

    car = library.design_inputs("example_4_3_1")
    box = GearRatioDesign(car.vehicle, car.engine, car.road,
                          **car.design).run().results.gearbox()
    pt = Powertrain(ENGINES[engine] if engine == "table" else car.engine, box,
                    shift=ShiftLogic("max_speed", 0.5))
    return PerformanceStudy(car.vehicle, pt, car.road)


def _first_call():
    """Print the times of the first and the second one-design call (fresh process)."""
    ratios = mixture(2, 3)[0][0]
    kw = engine_kw("quadratic")
    times = []
    for _ in range(2):
        t0 = time.perf_counter()
        performance.acceleration_performance(ratios, **CAR, **kw, **RUN)
        times.append(time.perf_counter() - t0)
    print(*times)


def startup(repeat):
    """Interpreter + import times (whole processes) and the first call."""
    py = sys.executable
    rows = {}
    for label, code in (("python -c pass", "pass"), ("import numpy", "import numpy"),
                        ("import drivetrain", "import drivetrain"),
                        ("import drivetrain.performance", "import drivetrain.performance"),
                        ("import drivetrain.workflows.performance",
                         "import drivetrain.workflows.performance")):
        rows[label] = _bench.process_wall([py, "-c", code], repeat=repeat).median
    firsts = []
    for _ in range(3):
        out = subprocess.run([py, __file__, "--first-call"], check=True,
                             capture_output=True, text=True).stdout.split()
        firsts.append([float(x) for x in out])
    rows["first call"] = float(np.median([f[0] for f in firsts]))
    rows["second call"] = float(np.median([f[1] for f in firsts]))
    return rows


# -- main --------------------------------------------------------------------------
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="small sizes (< 60 s)")
    ap.add_argument("--processes", type=int, default=2)
    ap.add_argument("--designs", type=int, help="quadratic-curve designs per repeat")
    ap.add_argument("--table-designs", type=int, help="table-engine designs per repeat")
    ap.add_argument("--sample", type=int, help="reference sample size (>= 3)")
    ap.add_argument("--repeat", type=int, default=5, help="timed repeats (median)")
    ap.add_argument("--first-call", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.first_call:
        _first_call()
        return
    quick = a.quick
    sizes = {"quadratic": a.designs or (40_000 if quick else 1_000_000),
             "table": a.table_designs or (4_000 if quick else 100_000)}
    n_sample = a.sample or (3 if quick else 12)
    mem_n = {"quadratic": 100_000 if quick else 1_000_000,  # chunked: bounded work memory
             "table": 10_000 if quick else 100_000}
    rep, procs = max(a.repeat, 1), a.processes
    t_start = time.perf_counter()
    la0 = _bench.load_average()
    print(f"bench_performance: {'quick' if quick else 'full'} sizes, median of {rep} "
          f"repeats, {procs} worker processes; load average at start {la0[0]:.2f}")
    print("  compiled kernels (numba, drivetrain[fast]): "
          + ("in use" if _fast.available() else
             f"not in use ({_fast._kernels.error or 'DRIVETRAIN_NUMBA=0'})"))
    for name, e in ENGINES.items():
        print(f"  engine {name}: {e.name or 'Example 4.3.3 (library example_4_3_3)'}; "
              f"{e.max_power / 1e3:.1f} kW at {e.max_power_speed / RPM:.0f} rpm, "
              f"{e.max_torque:.1f} N·m at {e.max_torque_speed / RPM:.0f} rpm")
    speeds = ENGINES["table"].table_speed
    print("  table knots [rpm]: " + " ".join(f"{s / RPM:.0f}" for s in speeds))
    print("  table torque [N·m]: " + " ".join(
        f"{t:.1f}" for t in ENGINES["table"].table_torque))
    summ = _bench.Summary("bench_performance summary")
    res = {}
    with _bench.Workers(procs) as pool:
        pool_startup = pool.startup
        for engine in ("quadratic", "table"):
            n = sizes[engine]
            groups = batch_task(engine, n, 1000, prepare_only=True)
            counts = []
            t1 = _bench.measure(lambda g=groups, e=engine, c=counts: c.append(
                batch_task(e, 0, 0, prepared=g)), repeat=rep, warmup=0)
            reasons = counts[0]
            t_np = None
            if _fast.available():
                # the same designs on the pure-numpy path, same process
                os.environ["DRIVETRAIN_NUMBA"] = "0"
                try:
                    t_np = _bench.measure(lambda g=groups, e=engine: batch_task(
                        e, 0, 0, prepared=g), repeat=rep, warmup=0)
                finally:
                    del os.environ["DRIVETRAIN_NUMBA"]
            jobs = [(engine, s, 2000 + k) for k, s in enumerate(_bench.split(n, procs))]
            tp = []
            for _ in range(rep):
                tmax, _out = pool.run(batch_task, jobs)
                tp.append(tmax)
            tp = _bench.Timing(tp)
            picks = sample(n_sample, 55)
            t_ref1 = float(np.median([reference_pass(engine, picks)[0]
                                      for _ in range(rep)]))
            _, refs = reference_pass(engine, picks)
            ref_jobs = [(engine, picks, rep)] * procs
            _, ref_out = pool.run(reference_task, ref_jobs)
            t_refp = max(ref_out)
            worst, same = largest_difference(engine, picks, refs)
            r1, rp = n / t1.median, n / tp.median
            res[engine] = dict(r1=r1, rp=rp, t_ref1=t_ref1, t_refp=t_refp, worst=worst)
            infeasible = reasons[1:4].sum() / reasons.sum()
            print(f"\n[{engine}] {n:,} designs per repeat, reasons "
                  + ", ".join(f"{k}: {c:,}" for k, c in enumerate(reasons) if c)
                  + f" ({100 * infeasible:.1f} % infeasible)")
            print(f"  1 process : {t1.median:.3f} s (spread {100 * t1.spread:.0f} %) "
                  f"-> {r1:,.0f} designs/s")
            if t_np is not None:
                print(f"  1 process, numpy path (DRIVETRAIN_NUMBA=0): {t_np.median:.3f} s "
                      f"-> {n / t_np.median:,.0f} designs/s; compiled kernels "
                      f"{t_np.median / t1.median:.2f}x faster")
                summ.add(f"compiled kernels vs numpy path, {engine} (1 proc.)",
                         t_np.median / t1.median, "x", ">= 3 (numba allowed)",
                         t_np.median / t1.median >= 3)
            print(f"  {procs} processes: {tp.median:.3f} s slowest worker (spread "
                  f"{100 * tp.spread:.0f} %) -> {rp:,.0f} designs/s, "
                  f"{rp / procs:,.0f} per core ({100 * rp / (procs * r1):.0f} % of the "
                  f"1-process rate per core)")
            print(f"  solve_ivp reference, {len(picks)} designs (weighted to the mix): "
                  f"{t_ref1 * 1e3:.1f} ms per design in 1 process, "
                  f"{t_refp * 1e3:.1f} ms per design per worker in {procs}")
            print(f"  speed-up per core: {r1 * t_ref1:,.0f}x (1 vs 1 process), "
                  f"{rp * t_refp / procs:,.0f}x ({procs} vs {procs}); largest relative "
                  f"difference {worst:.1e}, same outcome in {same}/{len(picks)}")
            tag = "13-point table" if engine == "table" else "quadratic curve"
            if engine == "table":
                summ.add(f"batch {tag}, {procs} cores", rp, "designs/s", ">= 1,000,000",
                         rp >= 1e6)
                summ.add(f"batch {tag}, per core ({procs} proc.)", rp / procs,
                         "designs/s", ">= 500,000", rp / procs >= 5e5)
            else:
                summ.add(f"batch {tag}, {procs} cores", rp, "designs/s", ">= 2,000,000",
                         rp >= 2e6)
                summ.add(f"batch {tag}, per core ({procs} proc.)", rp / procs,
                         "designs/s")
            summ.add(f"batch {tag}, 1 process", r1, "designs/s")
            summ.add(f"reference {tag}, 1 core", t_ref1 * 1e3, "ms/design")
            summ.add(f"speed-up per core, {tag}", r1 * t_ref1, "x", "(1 vs 1 process)")
            summ.add(f"largest rel. difference, {tag}", worst, "", "<= 2e-3",
                     worst <= 2e-3, f"same outcome {same}/{len(picks)}")

    print("\nper-call cost (median):")
    floors = {}
    for engine in ("quadratic", "table"):
        ratios = mixture(2, 3)[0][0]
        kw = engine_kw(engine)
        t = _bench.measure(lambda r=ratios, k=kw: performance.acceleration_performance(
            r, **CAR, **k, **RUN, quadrature_order=ORDER), repeat=rep, number=20)
        floors[engine] = t.median
        print(f"  1-design acceleration_performance ({engine}): {t.ms()}")
    runs = {}
    for engine in ("quadratic", "table"):
        s = study(engine)
        # (20 calls per repeat, as the measures-only rows: with 2 a cyclic
        # garbage collection of the whole heap -- ~40 ms once scipy and numba
        # are loaded -- landing in a repeat moved the median by up to 50 %)
        t = _bench.measure(s.run, repeat=rep, number=20)
        runs[engine] = t.median
        print(f"  PerformanceStudy.run() with its time history ({engine}, Example 4.3.1 "
              f"car): {t.ms()}")
    summ.add("one design, full history (quadratic)", runs["quadratic"] * 1e3, "ms",
             "<= 1 ms", runs["quadratic"] <= 1e-3, "PerformanceStudy.run()")
    summ.add("one design, full history (table)", runs["table"] * 1e3, "ms", "<= 1 ms",
             runs["table"] <= 1e-3)
    summ.add("one design, measures only (quadratic)", floors["quadratic"] * 1e3, "ms",
             "<= 0.3 ms", floors["quadratic"] <= 3e-4, "= the per-call floor")
    summ.add("one design, measures only (table)", floors["table"] * 1e3, "ms",
             "<= 0.3 ms", floors["table"] <= 3e-4)

    print("\npeak memory of one unchunked call (fresh child process):")
    for engine in ("quadratic", "table"):
        mem = _bench.peak_memory("bench_performance", "memory_case", engine,
                                 mem_n[engine])
        above = mem["rss_peak"] - mem["rss_inputs"]
        per = above / mem_n[engine]
        print(f"  {engine}, {mem_n[engine]:,} designs: inputs {mem['input_bytes'] / 1e6:.1f}"
              f" MB, peak RSS {above / 1e6:,.0f} MB above the inputs (tracemalloc peak "
              f"{mem['traced_peak'] / 1e6:,.0f} MB), {per:,.0f} B per design, call "
              f"{mem['seconds']:.2f} s")
        label = f"1 M designs, one call ({engine})"
        if mem_n[engine] == 1_000_000:
            summ.add(label, above / 1e6, "MB above in.", "<= 300 MB", above <= 300e6)
        else:
            # the call is chunked (performance.api.CHUNK_SIZE designs at a time), so
            # its work memory does not grow with the size: only the outputs (about
            # 100 B per design) do; a bound, not a measurement
            from drivetrain.performance.api import CHUNK_SIZE

            est = (above + 100.0 * (1e6 - mem_n[engine])) / 1e6
            note = (f"measured at {mem_n[engine]:,} (> chunk {CHUNK_SIZE:,}) + outputs"
                    if mem_n[engine] > CHUNK_SIZE else
                    f"extrapolated from {mem_n[engine]:,}")
            summ.add(label, est, "MB above in.", "<= 300 MB", est <= 300, note)

    print("\nstart-up (reported apart; in no rate above):")
    st = startup(rep)
    for label, t in st.items():
        print(f"  {label}: {t * 1e3:.0f} ms" + ("" if "call" in label else
                                                 " (whole process, median)"))
    print(f"  start of {procs} worker processes (fork + first task): "
          f"{pool_startup * 1e3:.0f} ms")
    summ.add("start-up: import drivetrain.performance", st[
        "import drivetrain.performance"] * 1e3, "ms", "", None, "whole process")
    summ.add("start-up: first 1-design call", st["first call"] * 1e3, "ms")
    summ.add(f"start-up: {procs} worker processes", pool_startup * 1e3, "ms")
    summ.print()
    la1 = _bench.load_average()
    print(f"total {time.perf_counter() - t_start:.0f} s; load average at the end "
          f"{la1[0]:.2f}")


if __name__ == "__main__":
    main()
