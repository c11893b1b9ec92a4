"""``drivetrain design``: gear ratios for a vehicle, a summary table and an HTML report."""

from __future__ import annotations

import click

from drivetrain.cli._common import (
    check_output_path,
    dumps,
    naming,
    print_table,
    write_atomic,
)
from drivetrain.exceptions import InfeasibleDesignError
from drivetrain.progression import SPACINGS

DEFAULT_REPORT = "drivetrain-report.html"


def run_design(path=None, full=True, spacing=None):
    """Load inputs (or the default vehicle) and run the design project.

    Returns ``(inputs, project)``: the file's inputs and the
    :class:`~drivetrain.workflows.project.DesignProjectResult` bundle (with
    ``full=False`` only the ratio design, gearbox need and adhesion studies).
    `spacing` overrides the file's ``[design] spacing``.
    """
    from dataclasses import replace

    from drivetrain.io.vehicle import default_inputs, load_design, project_from_inputs

    inputs = default_inputs() if path is None else load_design(path)
    if spacing is not None:
        inputs = replace(inputs, design={**inputs.design, "spacing": spacing})
    source = (
        "built-in default vehicle (Example 4.3.1/4.3.3)" if path is None else str(path)
    )
    from drivetrain.schemas._checks import check_top_speed

    project = project_from_inputs(inputs, source, full=full)
    with naming(source):
        try:
            result = project.run().results
        except InfeasibleDesignError as exc:
            raise InfeasibleDesignError(f"{source}: {exc}") from None
        design = result.ratio_design
        check_top_speed(max(design.top_speed, design.max_top_speed), source)
    return inputs, result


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
    best = int(r.top_speed_per_gear.argmax())
    other = ""
    if r.top_speed_per_gear[best] > r.top_speed * (1 + 1e-9):
        # an overdrive top gear: a lower gear reaches a higher speed
        other = (f"; gear {best + 1} reaches "
                 f"{r.top_speed_per_gear[best] / KPH:.1f} km/h")
    click.echo(
        f"final drive {r.final_drive_ratio:.3f} | top speed in top gear "
        f"{r.top_speed / KPH:.1f} km/h at {r.top_speed_engine_speed / RPM:.0f} rpm "
        f"(max possible {r.max_top_speed / KPH:.1f} km/h{other}) | gradeability "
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
@click.option(
    "--spacing",
    type=click.Choice(SPACINGS.names()),
    default=None,
    help="Intermediate-gear spacing method (overrides the file's [design] spacing).",
)
def command(vehicle_file, output, as_json, no_report, save_inputs, spacing):
    """Design the gear ratios of VEHICLE_FILE (default: the chapter's car)."""
    from drivetrain.report.design import design_report

    if as_json and click.get_current_context().get_parameter_source("output") is \
            click.core.ParameterSource.DEFAULT:
        no_report = True  # --json writes a report only when -o asks for one
    check_output_path(None if no_report else output)
    check_output_path(save_inputs, "--save-inputs")
    inputs, project = run_design(vehicle_file, full=not no_report, spacing=spacing)
    with naming(project.source):
        html = None if no_report else design_report(project)
    # everything is computed before anything is written
    if save_inputs:
        from drivetrain.io.vehicle import dumps_toml

        write_atomic(save_inputs, dumps_toml(inputs))
    if html is not None:
        write_atomic(output, html)
    if as_json:
        click.echo(
            dumps(
                {
                    "inputs": project.inputs,
                    "source": project.source,
                    "ratio_design": project.ratio_design,
                }
            )
        )
    else:
        _summary(project.ratio_design)
        if html is not None:
            click.echo(f"report written to {output}")
