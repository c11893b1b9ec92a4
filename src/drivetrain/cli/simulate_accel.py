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
    """Inputs and gearbox: ``(inputs, gearbox, source)``.

    The gearbox is the file's ``[gearbox]`` table, or the ratios its
    ``[design]`` table designs (:func:`~drivetrain.workflows.project.gearbox_or_design`).
    """
    from drivetrain.io.vehicle import default_inputs, load_design
    from drivetrain.workflows.project import gearbox_or_design

    inputs = default_inputs() if path is None else load_design(path)
    source = DEFAULT_SOURCE if path is None else str(path)
    with naming(source):
        gearbox = gearbox_or_design(inputs.vehicle, inputs.engine, inputs.road,
                                    inputs.gearbox, inputs.design)
    return inputs, gearbox, source


def _shift(text):
    """A registered shift rule's name, or an upshift engine speed given in rpm."""
    from drivetrain.exceptions import ParameterError
    from drivetrain.shifting.rules import SHIFT_RULES
    from drivetrain.units import RPM

    if text in SHIFT_RULES:
        return text
    try:
        rpm = float(text)
    except ValueError:
        rpm = None
    if rpm is None or not 0 < rpm <= 30_000:
        raise ParameterError(
            f"--shift must be one of {', '.join(SHIFT_RULES.names())} or an engine "
            f"speed in (0, 30000] rpm, got {text!r}")
    return rpm * RPM


def _converter(name):
    """A library converter by name, or a converter file."""
    from pathlib import Path

    from drivetrain import library

    if name is None:
        return library.converter(library.DEFAULT_CONVERTER)
    if name in library.names("converters"):
        return library.converter(name)
    if Path(name).suffix.lower() in (".toml", ".csv") or Path(name).exists():
        from drivetrain.io.converter import load_converter

        return load_converter(name)[0]
    from drivetrain.exceptions import ParameterError

    raise ParameterError(
        f"--converter must be a library converter ({', '.join(library.names('converters'))})"
        f" or a converter file, got {name!r}")


def _schedule(name):
    """A library shift schedule by name, or a schedule file."""
    from drivetrain.io.schedule import load_schedule

    return load_schedule(name)[0]


def _check_options(engine, shift_time, launch_rpm, shift=None):
    """--shift-time within [0, 10] s; --launch-rpm and a --shift speed within the
    engine's speeds, stated in rpm as given."""
    import math

    from drivetrain.exceptions import ParameterError
    from drivetrain.units import RPM

    if not 0 <= shift_time <= 10:
        raise ParameterError(f"--shift-time must be in [0, 10] s, got {shift_time!r}")
    if isinstance(shift, float):
        lo, hi, rpm = engine.idle_speed / RPM, engine.max_speed / RPM, shift / RPM
        if not lo < rpm <= hi * (1 + 1e-12):
            raise ParameterError(
                f"--shift {rpm:g} rpm must lie above idle ({lo:.0f} rpm) and at most "
                f"the maximum engine speed ({hi:.0f} rpm)")
    if launch_rpm is not None:
        if not engine.idle_speed > 0:
            raise ParameterError(
                "--launch-rpm needs an engine with a launch clutch; an electric motor "
                "starts in gear from standstill")
        lo, hi = engine.idle_speed / RPM, engine.max_speed / RPM
        if not (math.isfinite(launch_rpm) and lo <= launch_rpm <= hi):
            raise ParameterError(
                f"--launch-rpm must lie between idle and the maximum engine speed, "
                f"{lo:.0f}–{hi:.0f} rpm, got {launch_rpm!r}")


def _sweep(inputs, powertrain, n, seed, as_json):
    from rich.progress import Progress

    from drivetrain.exceptions import ParameterError
    from drivetrain.schemas._limits import resource_limit
    from drivetrain.units import KPH
    from drivetrain.workflows.project import performance_sweep

    if n < 1:
        raise ParameterError(f"--sweep must be >= 1, got {n}")
    limit = resource_limit("sweep_designs")
    if n > limit:
        raise ParameterError(
            f"--sweep {n} designs is above the limit {limit:,.0f} (raise it with "
            "drivetrain --resource-factor)")
    with Progress(transient=True) as bar:
        task = bar.add_task(f"{n} designs", total=n)
        sweep = performance_sweep(
            inputs.vehicle, powertrain, inputs.road, n, seed,
            progress=lambda done, total: bar.update(task, completed=done))
    if as_json:
        click.echo(dumps(sweep))
        return
    summary, res, best = sweep.summary(), sweep.batch, sweep.best
    click.echo(f"{n} geometric designs around the gearbox's ratios: "
               f"{summary['feasible']} feasible, {summary['reached_100']} reach "
               f"100 km/h")
    if summary["best_time_0_100_s"] is not None:
        click.echo(f"best 0–100 km/h {summary['best_time_0_100_s']:.2f} s with "
                   f"overall ratios "
                   f"{', '.join(f'{x:.2f}' for x in sweep.overall_ratios[best])}; "
                   f"median {summary['median_time_0_100_s']:.2f} s; best 400 m "
                   f"{res.time_400m[best]:.2f} s at "
                   f"{res.exit_speed_400m[best] / KPH:.1f} km/h")


def _cvt_study(inputs, gearbox, cvt_name, launch_rpm, source):
    """The CVT study of --transmission cvt: the CVT on this file's vehicle, with
    the file's gearbox beside it."""
    from drivetrain.components.powertrain import SlippingClutch
    from drivetrain.io.cvt import resolve_cvt
    from drivetrain.units import RPM
    from drivetrain.workflows.cvt import CVTStudy

    cvt, _, cvt_source = resolve_cvt(cvt_name)
    coupling = None if launch_rpm is None else SlippingClutch(launch_rpm * RPM)
    with naming(f"{source} with {cvt_source}"):
        return CVTStudy(cvt, inputs.vehicle, inputs.engine, inputs.road, gearbox,
                        coupling=coupling).run().results


def _print_gears(result):
    """The per-gear table and, where a cell shows "N/P", the line explaining it."""
    from drivetrain.report.performance import GEAR_COLUMNS, gear_legend, gear_rows

    print_table("Per gear", GEAR_COLUMNS, gear_rows(result))
    if (legend := gear_legend(result)) is not None:
        click.echo(legend)


def _amt_dct(inputs, powertrain, source, kind, as_json, sweep, report_path):
    """--transmission amt|dct: the run and its comparison with the manual."""
    from drivetrain.exceptions import ParameterError
    from drivetrain.report.performance import measures_rows
    from drivetrain.workflows.shift_transmissions import shift_transmission_run

    if sweep is not None:
        raise ParameterError(f"--transmission {kind} runs one design: --sweep does not "
                             "apply")
    with naming(source):
        result, comparison = shift_transmission_run(inputs.vehicle, powertrain,
                                                    inputs.road, kind)
    html = None
    if report_path:
        from drivetrain.report.html import render
        from drivetrain.report.performance import shift_transmission_section

        with naming(source):
            html = render("drivetrain simulate accel",
                          [shift_transmission_section(result, comparison, kind)],
                          subtitle=f"{inputs.vehicle.name or 'vehicle'} — {source}")
    if as_json:
        click.echo(dumps({"source": source, "transmission": kind, **result.to_dict(),
                          "comparison": comparison.to_dict()}))
    else:
        print_table(f"Full-throttle performance ({kind.upper()}) — "
                    f"{inputs.vehicle.name or source}", ["quantity", "value", "unit"],
                    measures_rows(result))
        _print_gears(result)
        click.echo(comparison.explanation)
    if html is not None:
        write_atomic(report_path, html)
        if not as_json:
            click.echo(f"report written to {report_path}")


@click.command("accel")
@click.argument("vehicle_file", required=False, type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print the results as JSON.")
@click.option("--shift", default="max_speed", show_default=True,
              help="Upshift rule (a name of drivetrain.shifting.rules.SHIFT_RULES: "
                   "max_speed, optimal) or an engine speed in rpm.")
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
@click.option("--transmission",
              type=click.Choice(["manual", "automatic", "cvt", "amt", "dct"]),
              default="manual", show_default=True,
              help="manual: launch clutch and interrupted shifts; automatic: a torque "
                   "converter (--converter) and power-on shifts, compared with the "
                   "manual; cvt: a continuously variable transmission (--cvt) with "
                   "the engine at its maximum-power speed, beside the manual; amt: "
                   "shift times and interruptions from the actuator sequence; dct: "
                   "power-on clutch-to-clutch upshifts; both beside the manual.")
@click.option("--cvt", "cvt_name", default=None,
              help="CVT of --transmission cvt: a CVT file or a library name "
                   "(drivetrain library; default: the library's push-belt CVT).")
@click.option("--converter", "converter_name", default=None,
              help="Torque converter of --transmission automatic: a library name "
                   "(drivetrain library) or a converter file (default: the "
                   "library's passenger-car converter).")
@click.option("--schedule", "schedule_name", default=None,
              help="Shift schedule of --transmission automatic (a library name or a "
                   "schedule file): upshifts and lock-up on its full-throttle lines "
                   "(default: the --shift rule, lock-up by the converter).")
@click.option("--seed", default=0, show_default=True, type=int,
              help="Random seed of --sweep.")
def command(vehicle_file, as_json, shift, shift_time, launch_rpm, report_path, sweep,
            seed, transmission, converter_name, schedule_name, cvt_name):
    """Full-throttle 0–100 km/h, 80–120 km/h, 400 m of VEHICLE_FILE."""
    from drivetrain.components.powertrain import Powertrain, ShiftLogic, SlippingClutch
    from drivetrain.units import RPM
    from drivetrain.workflows.project import performance_run

    check_output_path(report_path)
    inputs, gearbox, source = load_inputs(vehicle_file)
    _check_options(inputs.engine, shift_time, launch_rpm, _shift(shift))
    if transmission == "automatic":
        from drivetrain.exceptions import ParameterError

        if launch_rpm is not None or sweep is not None:
            raise ParameterError(
                "--transmission automatic launches from the converter's stall point "
                "and runs one design: --launch-rpm and --sweep do not apply")
        rule = _shift(shift) if schedule_name is None else _schedule(schedule_name)
        with naming(source):
            powertrain = Powertrain(inputs.engine, gearbox,
                                    coupling=_converter(converter_name),
                                    shift=ShiftLogic(rule, 0.0))
    elif converter_name is not None or schedule_name is not None:
        from drivetrain.exceptions import ParameterError

        raise ParameterError("--converter and --schedule need --transmission automatic")
    if cvt_name is not None and transmission != "cvt":
        from drivetrain.exceptions import ParameterError

        raise ParameterError("--cvt needs --transmission cvt")
    if transmission == "cvt" and sweep is not None:
        from drivetrain.exceptions import ParameterError

        raise ParameterError("--transmission cvt runs one design: --sweep does not "
                             "apply")
    if transmission != "automatic":  # the manual, also beside a CVT
        with naming(source):
            powertrain = Powertrain(
                inputs.engine, gearbox,
                coupling=None if launch_rpm is None else SlippingClutch(launch_rpm * RPM),
                shift=ShiftLogic(_shift(shift), shift_time))
    if transmission in ("amt", "dct"):
        _amt_dct(inputs, powertrain, source, transmission, as_json, sweep, report_path)
        return
    if sweep is not None:
        if report_path:
            from drivetrain.exceptions import ParameterError

            raise ParameterError(
                "-o/--output writes the report of a single run; --sweep prints its "
                "summary (or --json) only: give one of them")
        with naming(source):
            _sweep(inputs, powertrain, sweep, seed, as_json)
        return
    from drivetrain.schemas._checks import check_top_speed

    with naming(source):
        run = performance_run(inputs.vehicle, powertrain, inputs.road)
        check_top_speed(run.results.top_speed, source)
    result = run.results
    cvt = None
    if transmission == "cvt":
        cvt = _cvt_study(inputs, gearbox, cvt_name, launch_rpm, source)
    html = None
    if report_path:
        from drivetrain.report.html import render
        from drivetrain.report.performance import performance_section

        with naming(source):
            sections = [performance_section(run)]
            if cvt is not None:
                from drivetrain.report.cvt import cvt_section

                sections.append(cvt_section(cvt))
            html = render("drivetrain simulate accel", sections,
                          subtitle=f"{inputs.vehicle.name or 'vehicle'} — {source}")
    if as_json:
        extra = {} if cvt is None else {"cvt": cvt.to_dict()}
        click.echo(dumps({"source": source, **result.to_dict(), **extra}))
    else:
        from drivetrain.report.performance import measures_rows

        print_table(f"Full-throttle performance — {inputs.vehicle.name or source}",
                    ["quantity", "value", "unit"], measures_rows(result))
        _print_gears(result)
        if result.reason != "ok":
            click.echo(f"note: {result.reason}")
        if run.comparison is not None:
            click.echo(run.comparison.explanation)
        if cvt is not None:
            from drivetrain.cli.cvt import print_result

            click.echo("The manual above; the CVT of the same vehicle:")
            print_result(cvt)
    if html is not None:
        write_atomic(report_path, html)
        if not as_json:
            click.echo(f"report written to {report_path}")
