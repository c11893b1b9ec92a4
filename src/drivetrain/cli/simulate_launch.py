"""``drivetrain simulate launch``: one clutch engagement, a summary and an HTML report.

The lead owns the ``simulate`` group; this module provides the click command
object ``command`` (name ``launch``) to be added to it.
"""

from __future__ import annotations

import click

from drivetrain.cli._common import check_output_path, dumps, print_table, write_atomic
from drivetrain.exceptions import DrivetrainError

DEFAULT_SOURCE = "built-in default scenario (Example 4.5.3, Table 4.11)"


def run_launch(path=None):
    """Load a launch file (or the default) and simulate: ``(inputs, result)``."""
    from drivetrain.io.launch import default_launch_dict, launch_from_dict, load_launch

    if path is None:
        inputs = launch_from_dict(default_launch_dict(), DEFAULT_SOURCE)
    else:
        inputs = load_launch(path)
    from drivetrain.schemas._checks import check_launch_result

    try:
        result = inputs.study.run().results
    except DrivetrainError as exc:  # e.g. a slope the clutch cannot hold: name the file
        raise type(exc)(f"{inputs.source}: {exc}") from None
    check_launch_result(result, inputs.source)
    return inputs, result


def build_report(inputs, result) -> str:
    """The HTML report as a string (nothing written here)."""
    from drivetrain.report import engagement as reng
    from drivetrain.report.html import render

    sections = [reng.inputs_section(inputs.data, inputs.source)]
    sections += reng.engagement_sections(result)
    return render(
        "drivetrain simulate launch",
        sections,
        subtitle="Clutch engagement after Mashadi & Crolla, Vehicle Powertrain "
        "Systems (2012), sec. 4.5.4. Equations cited by number.",
    )


@click.command("launch")
@click.argument("launch_file", required=False, type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True,
              help="Print the result (summary, events, histories) as JSON.")
@click.option("-o", "--output", type=click.Path(dir_okay=False),
              help="Write an HTML report to this file.")
@click.option("--no-history", is_flag=True, help="Leave time histories out of --json.")
def command(launch_file, as_json, output, no_history):
    """Simulate a clutch launch from LAUNCH_FILE (default: Example 4.5.3)."""
    from drivetrain.report.engagement import summary_rows

    check_output_path(output)
    inputs, result = run_launch(launch_file)
    html = build_report(inputs, result) if output else None
    if html is not None:
        write_atomic(output, html)
    if as_json:
        click.echo(dumps({"source": inputs.source, "inputs": inputs.data,
                          "result": result.to_dict(histories=not no_history)}))
        return
    print_table("Clutch engagement", ["quantity", "value", "unit"], summary_rows(result))
    from drivetrain.report.engagement import event_label

    for t, name in result.events:
        click.echo(f"  {t:8.4f} s  {event_label(name)}")
    click.echo(result.message)
    if output:
        click.echo(f"report written to {output}")
