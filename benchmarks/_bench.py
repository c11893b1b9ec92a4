"""Shared helpers of the benchmark scripts (not part of the package).

* :func:`measure` -- the median of >= 5 timed repeats (after a warm-up), with
  the spread; every figure the scripts print is such a median unless it says
  otherwise.
* :class:`Workers` -- a pool of worker processes that start each timed task
  together (a barrier), so that a 2-process figure is two cores busy at once;
  the rate is the work of all workers over the slowest worker's time, and the
  per-core figure is that rate divided by the number of processes.
* :func:`peak_memory` -- the peak resident memory of one call measured in a
  fresh child process, above the memory the child holds once its inputs are
  built (``/proc/self/status`` VmHWM after ``clear_refs``), and the
  tracemalloc peak of the same call.
* :func:`full_load_table` -- a 13-point full-throttle torque table from the
  two peak points a data sheet gives (maximum power and its speed, maximum
  torque and its speed), in the shape of a measured engine (below).
* :func:`eurosegment_cars` -- the real cars of
  ``/work/shared/data/vehicles/eurosegment_cars.csv`` as plain dicts.
* :class:`Summary` -- the table of measured figures, targets and PASS/MISS
  each script ends with.

Tests never run these scripts and never assert on time.
"""

from __future__ import annotations

import csv
import gc
import math
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

#: the shipped real-car table (see /work/shared/data/README.md)
EUROSEGMENT_CSV = Path(os.environ.get(
    "DRIVETRAIN_EUROSEGMENT_CSV", "/work/shared/data/vehicles/eurosegment_cars.csv"))

#: Measured full-load torque of a 1991 Geo Metro 1.0 L SI engine (speed [rad/s],
#: torque [N·m]; 81 N·m at 3477 rpm, 41 kW at 5700 rpm): ADVISOR data file
#: ``FC_SI41_emis`` (data source JDM & Associates, marked non-proprietary), as
#: shipped in /work/shared/data/engines/geo_metro_1l_si_full_load.csv. Its last
#: point is the maximum-power point.
GEO_METRO_FULL_LOAD = (
    (104.5, 61.0), (149.2, 67.6), (220.9, 73.7), (292.5, 78.5), (364.1, 80.9),
    (435.7, 77.3), (507.4, 76.2), (552.2, 73.3), (596.9, 68.7))

RPM = 2.0 * math.pi / 60.0


# -- timing ----------------------------------------------------------------------
class Timing:
    """Timed repeats of one task: ``median`` [s] and the spread of the repeats."""

    def __init__(self, times, per=1):
        self.times = [t / per for t in times]
        self.median = statistics.median(self.times)
        self.low, self.high = min(self.times), max(self.times)

    @property
    def spread(self):
        """(max - min) / median of the repeats. [-]"""
        return (self.high - self.low) / self.median if self.median > 0 else 0.0

    def ms(self):
        """'12.3 ms (median of 5, spread 4 %)' (seconds from 1 s on)."""
        t = (f"{self.median:.3g} s" if self.median >= 1.0 else
             f"{self.median * 1e3:.3g} ms")
        return f"{t} (median of {len(self.times)}, spread {100 * self.spread:.0f} %)"


def measure(fn, repeat=5, number=1, warmup=1):
    """Median time of `fn()` over `repeat` timed repeats of `number` calls each.

    Returns a :class:`Timing` of the time per call [s]; `warmup` untimed calls
    run first (imports, caches), so the start-up is never in the median. The
    garbage left by what ran before is collected first: a full collection of
    the heap an earlier phase left (~40 ms with numba and scipy loaded) is
    not the cost of `fn`. The collector stays on while `fn` runs, so the
    collections its own allocations cause are in the times.
    """
    gc.collect()
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(max(repeat, 1)):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append(time.perf_counter() - t0)
    return Timing(times, number)


def process_wall(argv, repeat=5, env=None, warmup=1):
    """Median wall time [s] of running `argv` as a whole new process."""
    def run():
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, env=env)
    return measure(run, repeat=repeat, warmup=warmup)


def load_average():
    """The 1-, 5- and 15-minute load averages (other engineers share the cores)."""
    try:
        return os.getloadavg()
    except OSError:
        return (math.nan,) * 3


# -- worker processes --------------------------------------------------------------
_BARRIER = None


def _init_worker(barrier):
    global _BARRIER
    _BARRIER = barrier


def _timed_task(payload):
    fn, args = payload
    prepared = fn(*args, prepare_only=True)       # build inputs, untimed
    _BARRIER.wait()
    t0 = time.perf_counter()
    out = fn(*args, prepared=prepared)
    return time.perf_counter() - t0, out


class Workers:
    """`processes` forked workers that run one task each, started together.

    ``run(fn, [args, ...])`` calls ``fn(*args, prepare_only=True)`` in each
    worker (untimed: builds and caches the inputs), waits until every worker
    is ready, then times ``fn(*args, prepared=...)``. It returns the slowest
    worker's time [s] and the outputs. `fn` must be a module-level function.
    """

    def __init__(self, processes):
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        self.processes = processes
        t0 = time.perf_counter()
        ctx = mp.get_context("fork")
        self._pool = ProcessPoolExecutor(processes, mp_context=ctx,
                                         initializer=_init_worker,
                                         initargs=(ctx.Barrier(processes),))
        list(self._pool.map(_noop, range(processes)))   # start every worker
        self.startup = time.perf_counter() - t0

    def run(self, fn, arglist):
        if len(arglist) != self.processes:
            raise ValueError("one task per worker")
        out = list(self._pool.map(_timed_task, [(fn, a) for a in arglist]))
        return max(o[0] for o in out), [o[1] for o in out]

    def close(self):
        self._pool.shutdown()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _noop(_):
    return os.getpid()


def split(n, parts):
    """`n` items in `parts` nearly equal shares."""
    return [n // parts + (k < n % parts) for k in range(parts)]


# -- memory ----------------------------------------------------------------------
def _status_kb(key):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    return -1


def _memory_child(queue, module, func, args):
    import importlib
    import tracemalloc

    sys.path.insert(0, str(Path(__file__).parent))
    fn = getattr(importlib.import_module(module), func)
    call, input_bytes = fn(*args)          # builds the inputs, returns the call
    call_small = getattr(call, "warmup", None)
    if call_small is not None:
        call_small()
    rss_inputs = _status_kb("VmRSS")
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")                   # reset VmHWM to the current RSS
        reset = True
    except OSError:
        reset = False
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    t0 = time.perf_counter()
    call()
    elapsed = time.perf_counter() - t0
    traced_peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    peak = _status_kb("VmHWM")
    queue.put(dict(rss_inputs=rss_inputs * 1024, rss_peak=peak * 1024,
                   hwm_reset=reset, traced_peak=traced_peak,
                   input_bytes=input_bytes, seconds=elapsed))


def peak_memory(module, func, *args):
    """Peak memory of one call, in a fresh (spawned) child process.

    ``module.func(*args)`` runs in the child and returns ``(call,
    input_bytes)``: `call` is the zero-argument call to measure and
    `input_bytes` the size of its input arrays. Returns a dict with the
    child's RSS once the inputs exist, its peak RSS during the call (bytes),
    the tracemalloc peak of the call (bytes, numpy's buffers included, which
    tracemalloc slows a little) and the call's time [s].
    """
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    p = ctx.Process(target=_memory_child, args=(q, module, func, args))
    p.start()
    out = q.get()
    p.join()
    return out


# -- engines and cars -------------------------------------------------------------
def _pchip(x, y, xq):
    from scipy.interpolate import PchipInterpolator

    return PchipInterpolator(x, y)(xq)


def full_load_table(max_power, max_power_speed, max_torque, max_torque_speed,
                    idle_speed=None, max_speed=None):
    """A 13-point full-throttle torque table through a data sheet's two peaks.

    The shape is that of the measured Geo Metro 1.0 L full-load curve
    (:data:`GEO_METRO_FULL_LOAD`), mapped piecewise-linearly in speed so that
    its torque peak falls on `max_torque_speed` and its power peak on
    `max_power_speed`: from idle to the torque peak its torque rise scaled to
    `max_torque`; from there to the power peak its *power* rise scaled from
    ``max_torque * max_torque_speed`` to `max_power` (so the power peaks at
    `max_power_speed`), the torque capped at `max_torque` (a plateau where
    the power rises faster than the measured engine's). Where a data sheet's
    power exceeds ``max_torque * max_power_speed`` (3 of the 101 shipped cars)
    the cap wins and the table's power peak is up to 7 % low. Assumptions
    (the data sheet has no more): idle ``min(1000 rpm, 0.6 max_torque_speed)``,
    maximum speed ``1.1 max_power_speed``, the torque above the power peak
    falling linearly to 90 % of the maximum power at the maximum speed.
    Knots: 5 from idle to the torque peak, 6 more to the power peak, 2 more to
    the maximum speed.

    Parameters
    ----------
    max_power : float
        Maximum power. [W]
    max_power_speed : float
        Speed of maximum power. [rad/s]
    max_torque : float
        Maximum torque. [N·m]
    max_torque_speed : float
        Speed of maximum torque (< `max_power_speed`). [rad/s]
    idle_speed, max_speed : float, optional
        Override the assumed idle and maximum speeds. [rad/s]

    Returns
    -------
    speeds, torques : list of float
        13 strictly increasing speeds [rad/s] and the torques [N·m].
    """
    import numpy as np

    w_t, w_p = float(max_torque_speed), float(max_power_speed)
    if not 0 < w_t < w_p:
        raise ValueError(f"need 0 < max_torque_speed ({w_t}) < max_power_speed ({w_p})")
    w_i = min(1000 * RPM, 0.6 * w_t) if idle_speed is None else float(idle_speed)
    w_m = 1.1 * w_p if max_speed is None else float(max_speed)
    geo = np.array(GEO_METRO_FULL_LOAD)
    g_w, g_t = geo[:, 0], geo[:, 1]
    k_t = int(np.argmax(g_t))
    g_max = g_t[k_t]
    rho = min(max_power / (w_p * max_torque), 1.0)
    # segment 1: idle -> torque peak, the measured rise
    u1 = np.linspace(0.0, 1.0, 5)
    s1 = w_i + u1 * (w_t - w_i)
    t1 = _pchip(g_w[:k_t + 1], g_t[:k_t + 1] / g_max,
                g_w[0] + u1 * (g_w[k_t] - g_w[0])) * max_torque
    # segment 2: torque peak -> power peak, the measured rise of the *power*
    # (so the power peaks at max_power_speed), torque capped at max_torque
    g_p = g_w[k_t:] * g_t[k_t:]
    q = (g_p - g_p[0]) / (g_p[-1] - g_p[0])
    u2 = np.linspace(0.0, 1.0, 7)[1:]
    q2 = _pchip(g_w[k_t:], q, g_w[k_t] + u2 * (g_w[-1] - g_w[k_t]))
    s2 = w_t + u2 * (w_p - w_t)
    p_t = max_torque * w_t
    t2 = np.minimum((p_t + q2 * (max_power - p_t)) / s2, max_torque)
    # segment 3: above the power peak (assumed), linear in torque
    t_end = 0.9 * max_power / w_m
    u3 = np.array([0.5, 1.0])
    s3 = w_p + u3 * (w_m - w_p)
    t3 = rho * max_torque + u3 * (t_end - rho * max_torque)
    speeds = np.concatenate([s1, s2, s3])
    torques = np.concatenate([t1, t2, t3])
    return speeds.tolist(), torques.tolist()


def _num(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else math.nan


def eurosegment_cars(path=EUROSEGMENT_CSV):
    """The real cars of the eurosegment table as dicts in SI units.

    Keys: ``id``, ``segment``, ``fuel``, ``transmission`` ('manual' or
    'automatic'), ``drive`` ('fwd', 'rwd', 'awd'), ``max_power`` [W],
    ``max_power_speed`` [rad/s], ``max_torque`` [N·m], ``max_torque_speed``
    [rad/s], ``gear_ratios`` (tuple), ``final_drive``, ``wheel_radius`` [m]
    (dynamic rolling radius), ``mass`` [kg] (running-order mass: unladen +
    75 kg driver), ``frontal_area`` [m²], ``wheelbase`` [m], ``time_0_100``
    [s] and ``top_speed`` [m/s] (published).
    """
    drives = {"front": "fwd", "rear": "rwd", "front+rear": "awd"}
    cars = []
    with open(path, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            ratios = tuple(float(x) for x in row[
                "Transmission  / Gear ratio-Gear Box Ratios"].strip("[] ").split("-"))
            cars.append(dict(
                id=row["Category-Item"], segment=row["vehicle-class"],
                fuel=row["Drive-Fuel"],
                transmission=row["General Specifications-Transmission"],
                drive=drives[row["Drive-Wheel drive"]],
                max_power=1e3 * _num(row, "Fuel Engine-Max power"),
                max_power_speed=_num(row, "Fuel Engine-Max power RPM") * RPM,
                max_torque=_num(row, "Fuel Engine-Max torque"),
                max_torque_speed=_num(row, "Fuel Engine-Max torque RPM") * RPM,
                gear_ratios=ratios,
                final_drive=_num(row, "Transmission  / Gear ratio-Final drive"),
                wheel_radius=_num(row, "Chassis-Rolling Radius Dynamic") / 1e3,
                mass=_num(row, "Weights-Running order mass"),
                frontal_area=_num(row, "Exterior sizes-Frontal area"),
                wheelbase=_num(row, "Exterior sizes-Wheelbase"),
                time_0_100=_num(row, "Performance-Acceleration 0-100 km/h"),
                top_speed=_num(row, "Performance-Top speed") / 3.6))
    return cars


# -- summary ---------------------------------------------------------------------
class Summary:
    """Measured figures beside their targets; ``print()`` ends each script."""

    def __init__(self, title):
        self.title = title
        self.rows = []

    def add(self, name, value, unit, target=None, ok=None, note=""):
        """One row; `ok` None prints '-' (a figure without a target)."""
        self.rows.append((name, value, unit, target or "", ok, note))

    def print(self):
        la = load_average()
        print()
        print(f"== {self.title} == (load average {la[0]:.2f} {la[1]:.2f} {la[2]:.2f}, "
              f"{os.cpu_count()} CPUs)")
        w = max(len(r[0]) for r in self.rows)
        for name, value, unit, target, ok, note in self.rows:
            flag = "-" if ok is None else ("PASS" if ok else "MISS")
            val = value if isinstance(value, str) else _fmt(value)
            print(f"  {name:<{w}}  {val:>12} {unit:<12} {target:<22} {flag:<4} {note}")


def _fmt(x):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    ax = abs(x)
    if ax >= 1e4:
        return f"{x:,.0f}"
    if ax >= 100:
        return f"{x:.0f}"
    if ax >= 1:
        return f"{x:.2f}"
    return f"{x:.3g}"


def quick_flag(argv=None):
    """True when ``--quick`` is among the arguments (small sizes, < 60 s)."""
    return "--quick" in (sys.argv[1:] if argv is None else argv)
