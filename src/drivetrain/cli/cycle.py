"""``drivetrain cycle [VEHICLE.toml] [--cycle NAME|FILE.csv] [--shift ...] [--transmission ...]``.

Fuel (or battery energy) of the vehicle file's gearbox over a driving cycle:
L/100 km, g CO2/km, energy flow, time and fuel per gear and phase,
infeasible seconds; ``-o`` writes an HTML report with the plots.

``--transmission automatic`` puts a torque converter (``--converter``, default
the library's passenger-car converter) between the engine and the file's own
gearbox (the same ratios as the manual, so the comparison isolates converter
and schedule) and runs a shift schedule (``--schedule``, default one generated
for this powertrain with lock-up from third, engine-speed part-throttle lines
or, with ``--part-throttle economy``, economy lines from the fuel map); the
manual's figure (the rule)
is printed beside it. ``--transmission cvt`` replaces the gearbox by a CVT
(``--cvt``, default the library's push-belt CVT) on its operating line.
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


@click.command("cycle")
@click.argument("vehicle_file", required=False, type=click.Path(dir_okay=False))
@click.option("--cycle", "cycle_name", default="wltc3b", show_default=True,
              help="A shipped cycle (wltc1, wltc2, wltc3a, wltc3b, udds, hwfet, us06, "
                   "nedc) or a CSV file (time_s, speed_kph | speed_m_per_s, optional "
                   "grade).")
@click.option("--shift", default=None,
              help="Gear choice: a name of drivetrain.cycles.GEAR_CHOICES (rule, "
                   "optimal, schedule, cvt); default rule, schedule with "
                   "--transmission automatic, cvt with --transmission cvt.")
@click.option("--transmission", type=click.Choice(["manual", "automatic", "cvt"]),
              default="manual", show_default=True,
              help="manual: the file's gearbox with a launch clutch; automatic: a "
                   "torque converter and a shift schedule on the same ratios, beside "
                   "the manual; cvt: a CVT on its operating line.")
@click.option("--converter", "converter_name", default=None,
              help="--transmission automatic: a library converter or a converter file "
                   "(default: the library's passenger-car converter).")
@click.option("--schedule", "schedule_name", default=None,
              help="--transmission automatic: a library shift schedule or a schedule "
                   "file with the gearbox's gear count (default: generated for the "
                   "powertrain, lock-up from third).")
@click.option("--part-throttle", "part_throttle",
              type=click.Choice(["engine_speed", "economy"]), default=None,
              help="--transmission automatic with a generated schedule: its "
                   "part-throttle lines, engine-speed lines rising with throttle "
                   "(default) or economy lines from the fuel map (upshift where the "
                   "next gear burns less fuel for the same wheel power).")
@click.option("--cvt", "cvt_name", default=None,
              help="--transmission cvt: a library CVT or a CVT file (default: the "
                   "library's push-belt CVT); its operating line, or the best-BSFC "
                   "ratio of the fuel map if it has none.")
@click.option("--min-dwell", default=1, show_default=True, type=int,
              help="--shift optimal: minimum seconds between shifts.")
@click.option("--no-skip-shifts", is_flag=True,
              help="--shift optimal: shift one gear at a time.")
@click.option("--fuel-map", default=None, type=click.Path(dir_okay=False),
              help="A fuel-map CSV (speed_rad_s, torque_Nm, bsfc_g_per_kWh); default "
                   "the shipped map scaled to the engine.")
@click.option("--json", "as_json", is_flag=True, help="Print the results as JSON.")
@click.option("-o", "--output", "report_path", default=None,
              type=click.Path(dir_okay=False), help="Also write an HTML report.")
def command(vehicle_file, cycle_name, shift, transmission, converter_name,
            schedule_name, cvt_name, min_dwell, no_skip_shifts, fuel_map, as_json,
            report_path, part_throttle=None):
    """Fuel and energy of VEHICLE_FILE over a driving cycle."""
    from drivetrain.cycles import GEAR_CHOICES
    from drivetrain.exceptions import ParameterError
    from drivetrain.io.cycle import load_fuel_map, resolve_cycle
    from drivetrain.io.vehicle import default_inputs, load_design
    from drivetrain.workflows.cycle import CycleStudy
    from drivetrain.workflows.project import gearbox_or_design

    check_output_path(report_path)
    if (converter_name or schedule_name) and transmission != "automatic":
        raise ParameterError("--converter and --schedule need --transmission automatic")
    if cvt_name and transmission != "cvt":
        raise ParameterError("--cvt needs --transmission cvt")
    if part_throttle and transmission != "automatic":
        raise ParameterError(f"--part-throttle shapes the shift schedule of "
                             f"--transmission automatic, got --transmission "
                             f"{transmission}", "part_throttle", part_throttle,
                             "--transmission automatic")
    if part_throttle and schedule_name:
        raise ParameterError("--part-throttle shapes a generated shift schedule: "
                             "leave it out with --schedule (the file's lines hold)",
                             "part_throttle", part_throttle, "no --schedule")
    if shift is None:
        shift = {"automatic": "schedule", "cvt": "cvt"}.get(transmission, "rule")
    if transmission == "automatic" and shift != "schedule":
        raise ParameterError(f"--transmission automatic runs --shift schedule (its "
                             f"lock-up comes from the schedule), got {shift!r}")
    if shift not in GEAR_CHOICES:
        raise ParameterError(f"--shift must be one of {list(GEAR_CHOICES)}, got "
                             f"{shift!r}", "shift", shift, f"one of {list(GEAR_CHOICES)}")
    options = {}
    if shift == "optimal":
        if not 1 <= min_dwell <= 60:
            raise ParameterError(f"--min-dwell must be in [1, 60] s, got {min_dwell}")
        options = {"min_dwell": min_dwell, "skip_shifts": not no_skip_shifts}
    elif min_dwell != 1 or no_skip_shifts:
        raise ParameterError("--min-dwell and --no-skip-shifts apply to --shift optimal "
                             "only")
    inputs = default_inputs() if vehicle_file is None else load_design(vehicle_file)
    source = DEFAULT_SOURCE if vehicle_file is None else str(vehicle_file)
    cycle = resolve_cycle(cycle_name)
    fuel = load_fuel_map(fuel_map) if fuel_map else None
    with naming(source):
        gearbox = gearbox_or_design(inputs.vehicle, inputs.engine, inputs.road,
                                    inputs.gearbox, inputs.design)
        powertrain = _powertrain(inputs, gearbox, transmission, converter_name,
                                 schedule_name, cvt_name)
        study = CycleStudy(inputs.vehicle, powertrain, cycle,
                           fuel=fuel, shift=shift, shift_options=options,
                           part_throttle_rule=part_throttle).run()
    r = study.results
    html = None
    if report_path:
        from drivetrain.report.cycle import cycle_section
        from drivetrain.report.html import render

        html = render("drivetrain cycle", [cycle_section(study)],
                      subtitle=f"{inputs.vehicle.name or 'vehicle'} — {source}")
    if as_json:
        click.echo(dumps({"source": source, **r.to_dict()}))
    else:
        from drivetrain.report.cycle import (
            automatic_text,
            energy_rows,
            gear_rows,
            phase_header,
            phase_rows,
            summary_rows,
        )

        print_table(f"Driving cycle — {inputs.vehicle.name or source}",
                    ["quantity", "value", "unit"], summary_rows(r))
        print_table("Energy flow", ["term", "energy [MJ]", "share of input [%]"],
                    energy_rows(r))
        print_table("Per phase", phase_header(r), phase_rows(r))
        if r.transmission == "cvt":
            click.echo(f"CVT: ratio {min(r.overall_ratio):.2f}–{max(r.overall_ratio):.2f}"
                       f" overall over the cycle ({r.shifts} ratio steps)")
        else:
            print_table("Per gear", ["gear", "time [s]", "input [MJ]"], gear_rows(r))
        text = automatic_text(r)
        if text:
            click.echo(text)
        if r.infeasible_seconds > 0:
            click.echo(f"note: {r.infeasible_seconds:g} s of the cycle cannot be "
                       f"followed (first at t = {r.infeasible_times[0]:g} s); run at "
                       "full load, the unmet wheel work counted")
    if html is not None:
        write_atomic(report_path, html)
        if not as_json:
            click.echo(f"report written to {report_path}")


def _powertrain(inputs, gearbox, transmission, converter_name, schedule_name, cvt_name):
    """The powertrain of --transmission: the file's gearbox (manual), the same
    gearbox behind a torque converter with a schedule (automatic), or a CVT."""
    from drivetrain.components.powertrain import Powertrain, ShiftLogic

    if transmission == "cvt":
        from drivetrain.io.cvt import resolve_cvt

        return Powertrain(inputs.engine, resolve_cvt(cvt_name)[0])
    if transmission == "automatic":
        from drivetrain.cli.simulate_accel import _converter, _schedule

        shift = ShiftLogic() if schedule_name is None else ShiftLogic(
            _schedule(schedule_name))
        pt = Powertrain(inputs.engine, gearbox, coupling=_converter(converter_name),
                        shift=shift)
        if schedule_name is not None:
            shift.rule.check_powertrain(pt, inputs.vehicle)
        return pt
    return Powertrain(inputs.engine, gearbox)
