"""``drivetrain simulate accel [VEHICLE.toml] [--json]``: the full-throttle tests.

0–100 km/h, 80–120 km/h kick-down, 0–400 m, top speed and gradeability per
gear for the file's gearbox (its ``[gearbox]`` table, or the ratios its
``[design]`` table designs). ``--sweep N`` evaluates N random ratio sets
around it with the batch engine and shows a progress bar.

The lead owns the ``simulate`` group; this module provides the click command
object ``command`` (name ``accel``).
"""

from __future__ import annotations

import click

from drivetrain.cli._common import (
    check_output_path,
    dumps,
    naming,
    print_table,
    write_atomic,
)

DEFAULT_SOURCE = "built-in default vehicle (Example 4.3.1/4.3.3)"


def load_inputs(path=None):
    """Inputs and gearbox: ``(inputs, gearbox, source)``."""
    from drivetrain.io.vehicle import default_inputs, load_design
    from drivetrain.workflows.ratio_design import GearRatioDesign

    inputs = default_inputs() if path is None else load_design(path)
    source = DEFAULT_SOURCE if path is None else str(path)
    gearbox = inputs.gearbox
    if gearbox is None:
        with naming(source):
            gearbox = GearRatioDesign(inputs.vehicle, inputs.engine, inputs.road,
                                      **inputs.design).run().results.gearbox()
    return inputs, gearbox, source


def _shift(text):
    from drivetrain.exceptions import ParameterError
    from drivetrain.units import RPM

    if text in ("max_speed", "optimal"):
        return text
    try:
        rpm = float(text)
    except ValueError:
        rpm = None
    if rpm is None or not 0 < rpm <= 30_000:
        raise ParameterError(
            f"--shift must be 'max_speed', 'optimal' or an engine speed in (0, 30000] "
            f"rpm, got {text!r}")
    return rpm * RPM


def _check_options(engine, shift_time, launch_rpm):
    """--shift-time within [0, 10] s, --launch-rpm within the engine's speeds (rpm)."""
    import math

    from drivetrain.exceptions import ParameterError
    from drivetrain.units import RPM

    if not 0 <= shift_time <= 10:
        raise ParameterError(f"--shift-time must be in [0, 10] s, got {shift_time!r}")
    if launch_rpm is not None:
        lo, hi = engine.idle_speed / RPM, engine.max_speed / RPM
        if not (math.isfinite(launch_rpm) and lo <= launch_rpm <= hi):
            raise ParameterError(
                f"--launch-rpm must lie between idle and the maximum engine speed, "
                f"{lo:.0f}–{hi:.0f} rpm, got {launch_rpm!r}")


def _sweep(inputs, gearbox, n, seed, options, as_json):
    import numpy as np
    from rich.progress import Progress

    from drivetrain.exceptions import ParameterError
    from drivetrain.io._limits import resource_limit
    from drivetrain.units import KPH
    from drivetrain.workflows.performance import PerformanceStudy

    if n < 1:
        raise ParameterError(f"--sweep must be >= 1, got {n}")
    limit = resource_limit("sweep_designs")
    if n > limit:
        raise ParameterError(
            f"--sweep {n} designs is above the limit {limit:,.0f} (raise it with "
            "drivetrain --resource-factor)")
    rng = np.random.default_rng(seed)
    base = gearbox.overall_ratios
    g = base.size
    lo = base[0] * rng.uniform(0.8, 1.2, n)
    hi = base[-1] * rng.uniform(0.85, 1.15, n)
    ratios = np.geomspace(lo, hi, g).T if g > 1 else lo[:, None]
    with Progress(transient=True) as bar:
        task = bar.add_task(f"{n} designs", total=n)
        res = PerformanceStudy.batch(
            inputs.vehicle, inputs.engine, ratios, inputs.road,
            progress=lambda done, total: bar.update(task, completed=done), **options)
    t = np.where(res.reached_100, res.time_0_100, np.inf)
    best = int(np.argmin(t))
    summary = {
        "designs": n, "feasible": int(res.feasible.sum()),
        "reached_100": int(res.reached_100.sum()),
        "best_overall_ratios": ratios[best].tolist(),
        "best_time_0_100_s": float(t[best]) if np.isfinite(t[best]) else None,
        "median_time_0_100_s": (float(np.median(t[np.isfinite(t)]))
                                if np.isfinite(t).any() else None),
    }
    if as_json:
        click.echo(dumps({"sweep": summary, "results": res.to_dict()}))
        return
    click.echo(f"{n} geometric designs around the file's ratios: "
               f"{summary['feasible']} feasible, {summary['reached_100']} reach "
               f"100 km/h")
    if summary["best_time_0_100_s"] is not None:
        click.echo(f"best 0–100 km/h {summary['best_time_0_100_s']:.2f} s with "
                   f"overall ratios {', '.join(f'{x:.2f}' for x in ratios[best])}; "
                   f"median {summary['median_time_0_100_s']:.2f} s; best 400 m "
                   f"{res.time_400m[best]:.2f} s at "
                   f"{res.exit_speed_400m[best] / KPH:.1f} km/h")


@click.command("accel")
@click.argument("vehicle_file", required=False, type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print the results as JSON.")
@click.option("--shift", default="max_speed", show_default=True,
              help="Upshift rule: max_speed, optimal, or an engine speed in rpm.")
@click.option("--shift-time", default=0.5, show_default=True, type=float,
              help="Torque interruption per upshift [s].")
@click.option("--launch-rpm", default=None, type=float,
              help="Engine speed held while the clutch slips [rpm] "
                   "(default: maximum-torque speed).")
@click.option("-o", "--output", "--report", "report_path", default=None,
              type=click.Path(dir_okay=False),
              help="Also write an HTML report with the plots (--report: old name).")
@click.option("--sweep", default=None, type=int,
              help="Evaluate this many random ratio sets around the gearbox.")
@click.option("--seed", default=0, show_default=True, type=int,
              help="Random seed of --sweep.")
def command(vehicle_file, as_json, shift, shift_time, launch_rpm, report_path, sweep,
            seed):
    """Full-throttle 0–100 km/h, 80–120 km/h, 400 m of VEHICLE_FILE."""
    from drivetrain.units import RPM
    from drivetrain.workflows.performance import PerformanceStudy

    check_output_path(report_path)
    inputs, gearbox, source = load_inputs(vehicle_file)
    _check_options(inputs.engine, shift_time, launch_rpm)
    options = dict(shift=_shift(shift), shift_time=shift_time,
                   launch_speed=None if launch_rpm is None else launch_rpm * RPM)
    if sweep is not None:
        with naming(source):
            _sweep(inputs, gearbox, sweep, seed, options, as_json)
        return
    from drivetrain.io._checks import check_top_speed

    with naming(source):
        study = PerformanceStudy(inputs.vehicle, inputs.engine, gearbox, inputs.road,
                                 **options).run()
        check_top_speed(study.results.top_speed, source)
    result = study.results
    html = None
    if report_path:
        from drivetrain.report.html import render
        from drivetrain.report.performance import performance_section

        with naming(source):
            html = render("drivetrain simulate accel",
                          [performance_section(inputs.vehicle, inputs.engine, gearbox,
                                               inputs.road, **options)],
                          subtitle=f"{inputs.vehicle.name or 'vehicle'} — {source}")
    if as_json:
        click.echo(dumps({"source": source, **result.to_dict()}))
    else:
        from drivetrain.report.performance import GEAR_COLUMNS, gear_rows, measures_rows

        print_table(f"Full-throttle performance — {inputs.vehicle.name or source}",
                    ["quantity", "value", "unit"], measures_rows(result))
        print_table("Per gear", GEAR_COLUMNS, gear_rows(result))
        if result.reason != "ok":
            click.echo(f"note: {result.reason}")
    if html is not None:
        write_atomic(report_path, html)
        if not as_json:
            click.echo(f"report written to {report_path}")
