"""Benchmark: the torque converter and the automatic's full-throttle run (issue 12).

1. 100,000 engine–converter matching points in one vectorized call: 100
   throttle positions × 1,000 converter variants (the library passenger-car
   characteristic with its capacity factor scaled 0.8–1.2, i.e. converter
   sizes) at one turbine speed, against the library default engine:
   :func:`drivetrain.converter.match_engine` with its converged bracketed
   root. Target <= 50 ms.
2. One full-throttle automatic run <= 5 ms. "One full-throttle run" is the
   batch path with one design: ``PerformanceStudy.batch(vehicle, powertrain,
   ratios[None, :])`` on the library automatic (``automatic_passenger_car``
   with the ``passenger_car_4speed_automatic`` converter, shifts at the
   maximum engine speed, shift time 0): the quasi-static converter launch
   from stall to lock-up in first gear
   (:func:`drivetrain.performance.converter_launch.converter_launch`, all its
   matching by :class:`drivetrain.converter.EngineMatch`), then the locked
   power-on upshifts of the batch engine, giving 0–100 km/h, 80–120 km/h
   (kick-down) and 0–400 m. Beside it, for reference and without a target:
   the same run in the time domain (``PerformanceStudy(...).run()``, the
   converter's pump dynamics integrated, the definition the batch path is
   tested against in ``tests/test_converter_launch.py``) and the batch path
   per design in a batch of 1,000 designs.

Every figure is the median of the stated repeats after a warm-up. Run:
``python benchmarks/bench_converter.py``.
"""

from __future__ import annotations

import statistics
import time
from importlib.resources import files

import _bench
import numpy as np


def _cpu_ms(fn, repeat=31):
    """Median CPU time of `fn()` in this process [ms] (beside the wall-clock
    median: on a shared machine it shows what waiting for a core adds)."""
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return statistics.median(times) * 1e3


def main():
    from drivetrain import converter as tc
    from drivetrain import library
    from drivetrain.components import Powertrain, ShiftLogic
    from drivetrain.io.vehicle import load_design
    from drivetrain.workflows import PerformanceStudy

    s = _bench.Summary("torque converter and the automatic")

    pc = library.converter("passenger_car_4speed_automatic")
    eng = library.default_engine()
    scale = np.linspace(0.8, 1.2, 1000)[:, None]
    batch = tc.characteristic(pc.speed_ratio, pc.torque_ratio,
                              capacity_factor=scale * np.asarray(pc.capacity_factor))
    throttle = np.linspace(0.05, 1.0, 100)[:, None]

    def match():
        return tc.match_engine(batch, 200.0, throttle, eng.torque, eng.idle_speed,
                               eng.max_speed)

    t = _bench.measure(match, repeat=5)
    m = match()
    s.add("100,000 matching points", t.median * 1e3, "ms", "<= 50 ms",
          t.median <= 0.050, f"{t.ms()}; {int(m.feasible.sum())} with an operating point")

    car = load_design(files("drivetrain.library") / "vehicles"
                      / "automatic_passenger_car.toml")
    pt = Powertrain(car.engine, car.gearbox, coupling=pc,
                    shift=ShiftLogic("max_speed", 0.0))
    ratios = pt.overall_ratios[None, :]

    def one_run():
        return PerformanceStudy.batch(car.vehicle, pt, ratios, car.road)

    t = _bench.measure(one_run, repeat=31)
    r = one_run()
    s.add("one full-throttle automatic run", t.median * 1e3, "ms", "<= 5 ms",
          t.median <= 0.005, f"{t.ms()}; batch path, 1 design: 0-100 km/h "
          f"{float(r.time_0_100[0]):.3f} s; CPU time {_cpu_ms(one_run):.2f} ms")

    ref = PerformanceStudy(car.vehicle, pt, car.road)
    t = _bench.measure(lambda: PerformanceStudy(car.vehicle, pt, car.road).run(),
                       repeat=5)
    t_ref = ref.run().results.time_0_100
    s.add("  the same run, time domain", t.median * 1e3, "ms", None, None,
          f"{t.ms()}; 0-100 km/h {t_ref:.3f} s (reference)")

    many = ratios * np.linspace(0.85, 1.15, 1000)[:, None]
    t = _bench.measure(lambda: PerformanceStudy.batch(car.vehicle, pt, many, car.road),
                       repeat=3)
    s.add("  batch path per design (1,000)", t.median * 1e3 / 1000, "ms", None, None,
          t.ms() + " for the batch")
    s.print()


if __name__ == "__main__":
    main()
