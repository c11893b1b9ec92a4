"""drivetrain against FASTSim 3.x's acceleration test, same 200 vehicles, one run.

Run: ``python benchmarks/compare_fastsim.py [--quick] [--repeat R] [--cars CSV]``.
FASTSim (NREL, ``pip install fastsim==3.1.0``) is not a dependency: without a
FASTSim 3.x (or without the car table) the script prints why and exits 0.

The vehicles
------------
200 vehicles from the shipped real cars (``/work/shared/data/vehicles/
eurosegment_cars.csv``, 101 rows; override with ``--cars`` or
``DRIVETRAIN_EUROSEGMENT_CSV``): every car at its running-order mass
(unladen + 75 kg driver) and then again 200 kg heavier, until there are 200
(rows that one of the tools rejects are left out of both and listed: 14
boxes whose listed ratios do not decrease -- two-output-shaft boxes such as
DCTs whose gears pair with two final drives, of which the table gives one).
Both tools get the same data from each row -- maximum power, mass, frontal
area, dynamic rolling radius, wheelbase, driven axle(s) -- and the same
assumptions for what the table lacks: drag coefficient 0.32, air density
1.2 kg/m³ (FASTSim's constant), rolling resistance 0.010, wheels 4 × 0.82 kg·m²
(FASTSim's 2012 Ford Fusion), CG height 0.55 m, static load on the driven axle
0.61 (front drive), 0.52 (rear drive, the rear share) or all of it (AWD; 0.55
front for drivetrain), peak adhesion 0.9, driveline efficiency 0.90, no
accessory load.

What each tool then does differently is its own model:

* FASTSim has no gears: the engine delivers up to its maximum power at any
  speed, its ceiling ramping from 1/6 of it over 6 s (the fuel-converter
  defaults of its conventional resource vehicles), through one transmission
  efficiency, limited by traction. Its acceleration test is the one of its
  label code (a 300 s, 10 Hz trace asking for 89.48 mph with trace misses
  allowed); the 0–100 km/h time is read from the achieved speed. It is timed
  on that trace and on the same trace cut to 40 s (enough for every vehicle
  here to pass 100 km/h), construction of ``SimDrive`` + ``run()`` per
  vehicle, and with the history read back into Python as well.
* drivetrain uses the row's gear ratios and final drive, the full-load torque
  as a 13-point table through the row's two data-sheet peaks
  (:func:`_bench.full_load_table`: measured Geo Metro shape, idle
  min(1000 rpm, 0.6 × the torque-peak speed), cut-off 1.1 × the power-peak
  speed), engine inertia 0.15 kg·m², upshifts at the cut-off speed taking
  0.3 s (manual) or 0.2 s (automatic: the table's 'automatic' covers torque
  converters, DCTs and CVTs; all are modelled as a stepped box with a
  slipping-clutch launch at the torque-peak speed). It is timed per vehicle
  for ``PerformanceStudy.run()`` (every measure with its full time history)
  and for the measures alone (one ``acceleration_performance`` call).

Every per-vehicle time is the median over >= 5 passes over all vehicles,
FASTSim and drivetrain passes alternating, each starting on a collected heap
(the other tool's garbage is not collected in its time; its own is). Both
0–100 km/h times are printed beside the published ones. Target of issue 10:
drivetrain's one design with its full time history >= 2× faster than
FASTSim's acceleration test per vehicle measured in the same run (the 40 s
trace, run only, is the figure compared: FASTSim's fastest variant).
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse
import copy
import gc
import statistics
import sys
import time
from pathlib import Path

import _bench
import numpy as np

ASSUMED = dict(drag_coefficient=0.32, air_density=1.2, rolling_resistance=0.010,
               wheel_inertia_each=0.82, cg_height=0.55, adhesion=0.9, efficiency=0.90,
               engine_inertia=0.15)
DRIVEN_SHARE = {"fwd": 0.61, "rwd": 0.52, "awd": 1.0}
FRONT_SHARE = {"fwd": 0.61, "rwd": 0.48, "awd": 0.55}
SHIFT_TIME = {"manual": 0.3, "automatic": 0.2}
MPH = 0.44704
ACCEL_MPH, HZ = 89.48, 10


def fastsim_or_reason():
    """(fastsim module, version) or (None, why it cannot run)."""
    try:
        from importlib.metadata import version

        import fastsim
    except Exception as exc:      # not installed, or its import fails
        return None, f"fastsim is not importable ({type(exc).__name__}: {exc})"
    ver = version("fastsim")
    if not ver.startswith("3."):
        return None, f"fastsim {ver} is installed; this comparison needs FASTSim 3.x"
    return fastsim, ver


def vehicles(cars, count):
    """`count` (car, mass) pairs: each car at running-order mass, then +200 kg."""
    out = []
    extra = 0.0
    while len(out) < count:
        for c in cars:
            if len(out) == count:
                break
            out.append((c, c["mass"] + extra))
        extra += 200.0
    return out


# -- drivetrain ----------------------------------------------------------------------
def drivetrain_study(car, mass):
    from drivetrain.components import (
        Engine,
        Gearbox,
        Powertrain,
        Road,
        ShiftLogic,
        Vehicle,
    )
    from drivetrain.workflows import PerformanceStudy

    speeds, torques = _bench.full_load_table(car["max_power"], car["max_power_speed"],
                                             car["max_torque"], car["max_torque_speed"])
    engine = Engine.from_table(speeds, torques, inertia=ASSUMED["engine_inertia"],
                               name=f"row {car['id']}")
    veh = Vehicle(mass=mass, wheel_radius=car["wheel_radius"],
                  rolling_resistance_coefficient=ASSUMED["rolling_resistance"],
                  drag_coefficient=ASSUMED["drag_coefficient"],
                  frontal_area=car["frontal_area"], air_density=ASSUMED["air_density"],
                  front_weight_fraction=FRONT_SHARE[car["drive"]],
                  cg_height_ratio=ASSUMED["cg_height"] / car["wheelbase"],
                  drive=car["drive"], driveline_efficiency=ASSUMED["efficiency"],
                  wheel_inertia=4 * ASSUMED["wheel_inertia_each"])
    pt = Powertrain(engine, Gearbox(car["gear_ratios"], car["final_drive"]),
                    shift=ShiftLogic("max_speed", SHIFT_TIME[car["transmission"]]))
    return PerformanceStudy(veh, pt, Road(adhesion_coefficient=ASSUMED["adhesion"]))


def measures_only(study):
    """The batch engine's measures of one design (what run() adds a history to)."""
    from drivetrain import performance

    pt = study.powertrain
    return performance.acceleration_performance(
        pt.overall_ratios, **study.model_parameters(), **study.run_options(),
        launch_speed=pt.launch_speed, quadrature_order=study.quadrature_order)


# -- FASTSim -------------------------------------------------------------------------
def fastsim_vehicle(fs, base, car, mass, index):
    d = copy.deepcopy(base)
    conv = d["pt_type"]["Conv"]
    p = car["max_power"]
    conv["fc"]["pwr_out_max_watts"] = p
    conv["fc"]["pwr_out_max_init_watts"] = p / 6.0
    conv["fc"]["pwr_ramp_lag_seconds"] = 6.0
    conv["transmission"]["eff_interp"] = ASSUMED["efficiency"]
    d["chassis"].update(
        drag_coef=ASSUMED["drag_coefficient"],
        frontal_area_square_meters=car["frontal_area"],
        wheel_rr_coef=ASSUMED["rolling_resistance"],
        wheel_inertia_kilogram_square_meters=ASSUMED["wheel_inertia_each"],
        num_wheels=4, wheel_radius_meters=car["wheel_radius"],
        cg_height_meters=ASSUMED["cg_height"], wheel_fric_coef=ASSUMED["adhesion"],
        drive_type=car["drive"].upper(),
        drive_axle_weight_frac=DRIVEN_SHARE[car["drive"]],
        wheel_base_meters=car["wheelbase"], glider_mass_kilograms=None,
        cargo_mass_kilograms=None)
    d["mass_kilograms"] = mass
    d["pwr_aux_base_watts"] = 0.0
    d["name"] = f"eurosegment {car['id']} #{index}"
    return fs.Vehicle.from_dict(d)


def accel_cycle(fs, length):
    """FASTSim's acceleration trace: 89.48 mph asked from t = 0, 10 Hz."""
    t = np.arange(0.0, length, 1.0 / HZ)
    v = np.full(t.size, ACCEL_MPH * MPH)
    v[0] = 0.0
    return fs.Cycle.from_dict(dict(time_seconds=t.tolist(),
                                   speed_meters_per_second=v.tolist(),
                                   grade=[0.0] * t.size))


def sim_params(fs):
    d = fs.SimParams.default().to_dict()
    d["trace_miss_opts"] = "Allow"
    return fs.SimParams.from_dict(d)


def fastsim_run(fs, veh, cyc, params):
    sd = fs.SimDrive(veh, cyc, params)
    sd.run()
    return sd


def time_to(sd, speed):
    """First time the achieved speed reaches `speed` (linear between steps)."""
    h = sd.to_dict()["veh"]["history"]
    v = np.asarray(h["speed_ach_meters_per_second"])
    t = np.asarray(h["time_seconds"])
    k = int(np.argmax(v >= speed))
    if v[k] < speed:
        return np.inf
    return float(t[k - 1] + (speed - v[k - 1]) / (v[k] - v[k - 1]) * (t[k] - t[k - 1]))


# -- main ----------------------------------------------------------------------------
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="20 vehicles")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--cars", type=Path, default=_bench.EUROSEGMENT_CSV)
    a = ap.parse_args(argv)
    fs, ver = fastsim_or_reason()
    if fs is None:
        print(f"compare_fastsim: skipped -- {ver}. Install FASTSim 3.x into this "
              f"environment (pip install fastsim==3.1.0; not a drivetrain dependency) "
              f"to run the comparison.")
        return 0
    if not a.cars.exists():
        print(f"compare_fastsim: skipped -- the car table {a.cars} is not there "
              f"(--cars or DRIVETRAIN_EUROSEGMENT_CSV).")
        return 0
    rep = max(a.repeat, 5)
    count = 20 if a.quick else 200
    cars = _bench.eurosegment_cars(a.cars)
    print(f"compare_fastsim: FASTSim {ver}, {count} vehicles from {len(cars)} cars of "
          f"{a.cars.name}; median of {rep} passes; load average "
          f"{_bench.load_average()[0]:.2f}")
    print("assumed for both: " + ", ".join(f"{k} {v}" for k, v in ASSUMED.items())
          + f"; driven-axle share {DRIVEN_SHARE}")

    base = fs.Vehicle.from_resource("2012_Ford_Fusion.yaml").to_dict()
    params = sim_params(fs)
    cyc_full, cyc_cut = accel_cycle(fs, 300.0), accel_cycle(fs, 40.0)
    # FASTSim's own label code runs the same test: check the procedure on its Fusion
    fusion = fs.Vehicle.from_resource("2012_Ford_Fusion.yaml")
    t60 = time_to(fastsim_run(fs, fusion, cyc_full, params), 60 * MPH)
    try:
        import json

        label = json.loads(fs.get_label_fe(fusion).to_json())["net_accel"]
    except Exception:      # the label code is FASTSim's, not needed here
        label = float("nan")
    print(f"procedure check, FASTSim's 2012 Ford Fusion 0–60 mph: {t60:.2f} s here, "
          f"{label:.2f} s from fastsim.get_label_fe")

    # a car is used when both tools accept its row (some rows' gear ratios do
    # not decrease: a data error that drivetrain rejects, FASTSim has no gears)
    usable, skipped = [], []
    for car in cars:
        try:
            drivetrain_study(car, car["mass"])
            fastsim_vehicle(fs, base, car, car["mass"], 0)
            usable.append(car)
        except Exception as exc:  # report, never hide
            skipped.append(f"{car['id']} ({type(exc).__name__}: {exc})")
    if skipped:
        print(f"{len(skipped)} of {len(cars)} cars not used: " + "; ".join(skipped))
    kept = vehicles(usable, count)
    studies = [drivetrain_study(c, m) for c, m in kept]
    fs_veh = [fastsim_vehicle(fs, base, c, m, i) for i, (c, m) in enumerate(kept)]
    n = len(studies)
    print(f"{n} vehicles: {len(usable)} cars at running-order mass, then +200 kg, ...")

    # warm-up, then alternate passes (FASTSim, drivetrain, FASTSim, ...); the
    # warm-up loads drivetrain's compiled kernels where numba is installed
    # (a process that has not loaded numba runs one-design calls on the numpy
    # path, performance._fast.MIN_DESIGNS), as a sweep over vehicles has them
    from drivetrain.performance import _fast

    kernels = _fast.available()
    print("drivetrain: " + ("compiled kernels (numba) loaded" if kernels else
                            "numpy path (numba not installed or switched off)"))
    fastsim_run(fs, fs_veh[0], cyc_cut, params)
    studies[0].run()
    measures_only(studies[0])
    timers = {k: [] for k in ("fs_full", "fs_cut", "fs_cut_hist", "dt_run", "dt_meas")}
    # (each pass starts on a collected heap: the garbage of the other tool's
    # pass is not collected in this one's time; a pass's own is)
    for _ in range(rep):
        gc.collect()
        t0 = time.perf_counter()
        for v in fs_veh:
            fastsim_run(fs, v, cyc_full, params)
        timers["fs_full"].append((time.perf_counter() - t0) / n)
        gc.collect()
        t0 = time.perf_counter()
        for s in studies:
            s.run()
        timers["dt_run"].append((time.perf_counter() - t0) / n)
        gc.collect()
        t0 = time.perf_counter()
        for v in fs_veh:
            fastsim_run(fs, v, cyc_cut, params)
        timers["fs_cut"].append((time.perf_counter() - t0) / n)
        gc.collect()
        t0 = time.perf_counter()
        for s in studies:
            measures_only(s)
        timers["dt_meas"].append((time.perf_counter() - t0) / n)
        gc.collect()
        t0 = time.perf_counter()
        for v in fs_veh:
            time_to(fastsim_run(fs, v, cyc_cut, params), 100 / 3.6)
        timers["fs_cut_hist"].append((time.perf_counter() - t0) / n)
    med = {k: statistics.median(v) for k, v in timers.items()}

    # the 0–100 km/h times of both tools
    t_fs = np.array([time_to(fastsim_run(fs, v, cyc_full, params), 100 / 3.6)
                     for v in fs_veh])
    t_fs_cut = np.array([time_to(fastsim_run(fs, v, cyc_cut, params), 100 / 3.6)
                         for v in fs_veh])
    t_dt = np.array([np.inf if s.results.time_0_100 is None else s.results.time_0_100
                     for s in studies])
    published = np.array([c["time_0_100"] for c, _ in kept])
    at_mass = np.array([m == c["mass"] for c, m in kept])
    print(f"\n{'row':>6} {'kg':>5} {'kW':>4} {'box':>9} {'published':>9} "
          f"{'FASTSim':>8} {'drivetrain':>10}  (0–100 km/h [s], first 12)")
    for (c, m), a_, b_, p_ in list(zip(kept, t_fs, t_dt, published, strict=True))[:12]:
        print(f"{c['id']:>6} {m:5.0f} {c['max_power'] / 1e3:4.0f} "
              f"{len(c['gear_ratios'])}-{c['transmission'][:4]:<5} {p_:9.1f} {a_:8.2f} "
              f"{b_:10.2f}")
    same_cut = np.allclose(t_fs, t_fs_cut, rtol=1e-12)
    print(f"0–100 km/h of all {n}: FASTSim reaches it in {np.isfinite(t_fs).sum()}, "
          f"drivetrain in {np.isfinite(t_dt).sum()} (the 40 s trace gives the same "
          f"FASTSim times: {same_cut})")
    ok = np.isfinite(t_fs) & np.isfinite(t_dt)
    for label_, t in (("FASTSim", t_fs), ("drivetrain", t_dt)):
        sel = ok & at_mass
        err = t[sel] / published[sel] - 1
        print(f"  {label_:>10} vs published (running-order mass, {sel.sum()} cars): "
              f"median {100 * np.median(err):+.0f} %, median |error| "
              f"{100 * np.median(np.abs(err)):.0f} %, within 15 %: "
              f"{np.mean(np.abs(err) <= 0.15):.0%}")
    r = t_dt[ok] / t_fs[ok]
    print(f"  drivetrain / FASTSim 0–100 km/h: median {np.median(r):.2f} "
          f"(range {r.min():.2f}–{r.max():.2f})")

    print("\ntime per vehicle (median of the passes):")
    print(f"  FASTSim acceleration test, 300 s trace, SimDrive + run(): "
          f"{med['fs_full'] * 1e3:.2f} ms")
    print(f"  FASTSim acceleration test, 40 s trace, SimDrive + run():  "
          f"{med['fs_cut'] * 1e3:.2f} ms")
    print(f"  FASTSim, 40 s trace, + reading its history to the 0–100 time: "
          f"{med['fs_cut_hist'] * 1e3:.2f} ms")
    print(f"  drivetrain PerformanceStudy.run() (measures + full time history): "
          f"{med['dt_run'] * 1e3:.2f} ms")
    print(f"  drivetrain measures only (one acceleration_performance call): "
          f"{med['dt_meas'] * 1e3:.2f} ms")
    ratio = med["fs_cut"] / med["dt_run"]
    print(f"  FASTSim (40 s, run only) / drivetrain run(): {ratio:.3f} "
          f"(> 1 means drivetrain is faster); FASTSim (300 s) / drivetrain run(): "
          f"{med['fs_full'] / med['dt_run']:.3f}; FASTSim (40 s) / drivetrain measures "
          f"only: {med['fs_cut'] / med['dt_meas']:.3f}")
    summ = _bench.Summary("compare_fastsim summary (1 process = 1 core)")
    summ.add("FASTSim accel test, 40 s trace", med["fs_cut"] * 1e3, "ms/vehicle")
    summ.add("FASTSim accel test, 300 s trace", med["fs_full"] * 1e3, "ms/vehicle")
    summ.add("drivetrain run() with history", med["dt_run"] * 1e3, "ms/vehicle",
             "<= 1 ms", med["dt_run"] <= 1e-3)
    summ.add("drivetrain measures only", med["dt_meas"] * 1e3, "ms/vehicle", "<= 0.3 ms",
             med["dt_meas"] <= 3e-4)
    summ.add("FASTSim / drivetrain time", ratio, "x", ">= 2", ratio >= 2.0,
             "40 s trace vs run()")
    summ.print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
