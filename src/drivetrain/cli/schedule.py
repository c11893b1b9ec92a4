"""``drivetrain schedule [SCHEDULE.toml | --generate VEHICLE] [--json] [-o report.html]``.

``--generate`` takes ``--part-throttle engine_speed|economy`` (the registry
:data:`drivetrain.shifting.schedule.PART_THROTTLE_RULES`), with ``economy``
the engine's fuel map (``--fuel-map``, default the library's, scaled to the
engine) and optionally the torque converter whose operating point counts
where the lock-up lines leave it open (``--converter``).

Prints the shift lines (Fig. 4.85), the lock-up lines, the gear set of the
``[automatic]`` table (elements, ratios, efficiencies, element torques,
off-going and on-coming elements) and the checks passed. Without a file the
library schedule ``passenger_car_4speed`` is read.
"""

from __future__ import annotations

import click

from drivetrain import library
from drivetrain.cli._common import (
    check_output_path,
    dumps,
    naming,
    print_table,
    write_atomic,
)
from drivetrain.shifting.schedule import PART_THROTTLE_RULES
from drivetrain.units import RPM


def _vehicle_inputs(name):
    from drivetrain.io.vehicle import load_design

    if name in library.names("vehicles"):
        return library.design_inputs(name)
    return load_design(name)


@click.command("schedule")
@click.argument("schedule_file", required=False)
@click.option("--generate", "generate", metavar="VEHICLE", default=None,
              help="Generate the lines for a vehicle file or library vehicle with a "
                   "[gearbox] table (rigid-coupling traction curves).")
@click.option("--vehicle", "vehicle", metavar="VEHICLE", default=None,
              help="Check a schedule file against this vehicle's gears and engine.")
@click.option("--hysteresis", type=click.FloatRange(0.02, 0.6), default=0.25,
              show_default=True, help="--generate: downshift fraction below upshift.")
@click.option("--part-load-rpm", type=click.FloatRange(300, 20000), default=None,
              help="--generate: upshift engine speed at zero throttle.")
@click.option("--lockup-from-gear", type=click.IntRange(1, 20), default=None,
              help="--generate: lowest gear with converter lock-up.")
@click.option("--part-throttle", "part_throttle",
              type=click.Choice(PART_THROTTLE_RULES.names()), default="engine_speed",
              show_default=True,
              help="--generate: part-throttle rule: an engine-speed line rising with "
                   "throttle, or economy lines from the fuel map (upshift where the "
                   "next gear burns less fuel for the same wheel power).")
@click.option("--fuel-map", default=None, type=click.Path(dir_okay=False),
              help="--part-throttle economy: a fuel-map CSV (speed_rad_s, torque_Nm, "
                   "bsfc_g_per_kWh); default the library map scaled to the engine.")
@click.option("--converter", "converter_name", default=None,
              help="--generate: a torque converter (library name or file) whose "
                   "operating point the economy lines use where the converter is "
                   "open.")
@click.option("-o", "--output", type=click.Path(dir_okay=False),
              help="Write an HTML report with the shift map to this file.")
@click.option("--json", "as_json", is_flag=True, help="Print the results as JSON.")
def command(schedule_file, generate, vehicle, hysteresis, part_load_rpm,
            lockup_from_gear, part_throttle, fuel_map, converter_name, output, as_json):
    """Shift schedule of an automatic: lines, lock-up, gear set and checks."""
    from drivetrain.components import Powertrain
    from drivetrain.exceptions import ParameterError
    from drivetrain.io.schedule import load_schedule
    from drivetrain.workflows.shift_schedule import ShiftScheduleStudy

    check_output_path(output)
    if generate and schedule_file:
        raise ParameterError("give a schedule file or --generate VEHICLE, not both",
                             "--generate", generate)
    if not generate and (part_throttle != "engine_speed" or fuel_map
                         or converter_name):
        raise ParameterError("--part-throttle, --fuel-map and --converter need "
                             "--generate VEHICLE", "--generate", None)
    if fuel_map and part_throttle != "economy":
        raise ParameterError("--fuel-map needs --part-throttle economy", "--fuel-map",
                             fuel_map, "only with --part-throttle economy")
    schedule = automatic = None
    source = generate or vehicle
    if not generate:
        schedule_file = schedule_file or "passenger_car_4speed"
        schedule, automatic = load_schedule(schedule_file)
        source = schedule_file
    pt = v = None
    if generate or vehicle:
        inputs = _vehicle_inputs(generate or vehicle)
        box = automatic or inputs.gearbox
        if box is None:
            # a design-only vehicle file: the gearbox its [design] table designs
            from drivetrain.workflows.project import gearbox_or_design

            with naming(generate or vehicle):
                box = gearbox_or_design(inputs.vehicle, inputs.engine, inputs.road,
                                        None, inputs.design)
        coupling = {}
        if converter_name:
            from drivetrain.cli.simulate_accel import _converter

            with naming(converter_name):
                coupling = {"coupling": _converter(converter_name)}
        pt = Powertrain(inputs.engine, box, **coupling)
        v = inputs.vehicle
    options = {"hysteresis": hysteresis, "lockup_from_gear": lockup_from_gear,
               "part_load_speed": None if part_load_rpm is None else part_load_rpm * RPM,
               "part_throttle_rule": part_throttle}
    if fuel_map:
        from drivetrain.io.cycle import load_fuel_map

        with naming(fuel_map):
            options["fuel"] = load_fuel_map(fuel_map)
    with naming(source):
        res = ShiftScheduleStudy(schedule, automatic, pt, v,
                                 options if generate else {}).run()
    html = None
    if output:
        from drivetrain.report.html import render
        from drivetrain.report.schedule import schedule_section

        html = render("Shift schedule", [schedule_section(res, str(source))],
                      subtitle=str(source))
    if as_json:
        click.echo(dumps({"source": str(source), "results": res.to_dict()}))
    else:
        from drivetrain.report.schedule import schedule_tables

        for title, cols, rows in schedule_tables(res):
            print_table(title, cols, rows)
    if html is not None:
        write_atomic(output, html)
        if not as_json:
            click.echo(f"report written to {output}")
