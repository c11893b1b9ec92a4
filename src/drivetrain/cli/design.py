"""``drivetrain design``: gear ratios for a vehicle, a summary table and an HTML report."""

from __future__ import annotations

import math

import click

from drivetrain.cli._common import (
    check_output_path,
    dumps,
    naming,
    print_table,
    write_atomic,
)

DEFAULT_REPORT = "drivetrain-report.html"


def run_design(path=None):
    """Load inputs (or the default vehicle) and run the ratio design.

    Returns ``(inputs, file_dict, source, design_result, adhesion_study, need)``.
    """
    from drivetrain.io.vehicle import (
        default_inputs,
        design_from_inputs,
        inputs_to_dict,
        load_design,
    )
    from drivetrain.workflows.ratio_design import (
        adhesion_study,
        gearbox_need,
    )

    inputs = default_inputs() if path is None else load_design(path)
    source = (
        "built-in default vehicle (Example 4.3.1/4.3.3)" if path is None else str(path)
    )
    from drivetrain.io._checks import check_top_speed

    with naming(source):
        design = design_from_inputs(inputs, source).run()
        check_top_speed(max(design.results.top_speed, design.results.max_top_speed),
                        source)
        study = adhesion_study(inputs.vehicle, inputs.engine.max_torque)
        need = gearbox_need(
            inputs.vehicle,
            inputs.engine,
            final_drive_ratio=design.results.final_drive_ratio,
        )
    return inputs, inputs_to_dict(inputs), source, design.results, study, need


def build_report(inputs, file_dict, source, result, study, need) -> str:
    """The whole HTML report as a string (nothing is written here)."""
    from drivetrain.report import design as rdesign
    from drivetrain.report.clutch import clutch_section
    from drivetrain.report.gears import tooth_section
    from drivetrain.report.html import render
    from drivetrain.report.performance import performance_section

    sections = [rdesign.inputs_section(file_dict, source), rdesign.need_section(need)]
    sections += rdesign.ratio_sections(result, study)
    # full-throttle performance with the designed ratios (sec. 4.3.4)
    sections.append(
        performance_section(
            inputs.vehicle, inputs.engine, result.gearbox(), inputs.road
        )
    )
    # tooth numbers for the designed gearbox ratios (sec. 4.4): transaxle for a
    # front-wheel drive, layshaft box otherwise
    layout = "transaxle" if inputs.vehicle.drive == "fwd" else "layshaft"
    gear_ratios = [float(x) for x in result.gearbox_ratios]
    # a transaxle makes each ratio in one pair on one tooth sum: allow up to 80
    # teeth (enough for the ~4.4:1 first gear of the default car on a 14-tooth
    # pinion with every gear within 2 %); interference limits Eq. 4.81 still apply
    max_teeth = 80 if layout == "transaxle" else 60
    max_teeth = max(max_teeth, math.ceil(14 * max(gear_ratios) * 1.02) + 1)
    sections.append(tooth_section(gear_ratios, layout=layout, max_teeth=max_teeth))
    # a single-plate dry clutch sized for the engine's maximum torque (sec. 4.5.2);
    # an electric motor starts from standstill and needs no launch clutch
    if getattr(inputs.engine, "kind", "engine") != "motor":
        sections.append(clutch_section(inputs.engine.max_torque, figures=False))
    name = inputs.vehicle.name or "vehicle"
    return render(
        f"drivetrain design — {name}",
        sections,
        subtitle="Gear-ratio design after Mashadi & Crolla, Vehicle "
        "Powertrain Systems (2012), ch. 4. All equations cited by number.",
    )


def _summary(result):
    from drivetrain.units import DEG, KPH, RPM

    r = result
    rows = []
    for i in range(r.number_of_gears):
        step = f"{r.steps[i]:.3f}" if i < r.number_of_gears - 1 else ""
        rows.append(
            (
                str(i + 1),
                f"{r.gearbox_ratios[i]:.3f}",
                f"{r.overall_ratios[i]:.3f}",
                step,
                f"{r.speed_at_max_engine_speed[i] / KPH:.1f}",
                f"{r.top_speed_per_gear[i] / KPH:.1f}",
            )
        )
    print_table(
        "Gear ratios",
        ["gear", "gearbox", "overall", "step", "v at ω_max [km/h]", "top speed [km/h]"],
        rows,
    )
    click.echo(
        f"final drive {r.final_drive_ratio:.3f} | top speed {r.top_speed / KPH:.1f} km/h "
        f"at {r.top_speed_engine_speed / RPM:.0f} rpm (max possible "
        f"{r.max_top_speed / KPH:.1f} km/h) | gradeability "
        f"{min(r.gradeability_friction, r.gradeability_torque[0]) / DEG:.1f}° "
        f"(adhesion {r.gradeability_friction / DEG:.1f}°, torque "
        f"{r.gradeability_torque[0] / DEG:.1f}°)"
    )
    for w in r.warnings:
        click.echo(f"warning: {w}", err=True)


@click.command("design")
@click.argument("vehicle_file", required=False, type=click.Path(dir_okay=False))
@click.option(
    "-o",
    "--output",
    default=DEFAULT_REPORT,
    show_default=True,
    type=click.Path(dir_okay=False),
    help="HTML report to write (with --json: only when given).",
)
@click.option(
    "--json",
    "as_json",
    is_flag=True,
    help="Print every result as JSON on standard output.",
)
@click.option("--no-report", is_flag=True, help="Do not write the HTML report.")
@click.option(
    "--save-inputs",
    type=click.Path(dir_okay=False),
    help="Also write the inputs back as a TOML design file (round trip).",
)
def command(vehicle_file, output, as_json, no_report, save_inputs):
    """Design the gear ratios of VEHICLE_FILE (default: the chapter's car)."""
    if as_json and click.get_current_context().get_parameter_source("output") is \
            click.core.ParameterSource.DEFAULT:
        no_report = True  # --json writes a report only when -o asks for one
    check_output_path(None if no_report else output)
    check_output_path(save_inputs, "--save-inputs")
    inputs, file_dict, source, result, study, need = run_design(vehicle_file)
    with naming(source):
        html = (
            None
            if no_report
            else build_report(inputs, file_dict, source, result, study, need)
        )
    # everything is computed before anything is written
    if save_inputs:
        from drivetrain.io.vehicle import dumps_toml

        write_atomic(save_inputs, dumps_toml(inputs))
    if html is not None:
        write_atomic(output, html)
    if as_json:
        click.echo(
            dumps({"inputs": file_dict, "source": source, "ratio_design": result})
        )
    else:
        _summary(result)
        if html is not None:
            click.echo(f"report written to {output}")
