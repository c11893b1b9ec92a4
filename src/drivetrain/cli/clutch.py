"""``drivetrain clutch [CLUTCH.toml] [-o report.html] [--json]``: a dry clutch study.

Capacity and pressures of the plate, the diaphragm-spring curve with its set
point and wear-in range, clamp and release loads against bearing travel, the
pedal map and a linear pedal release. Without a file the built-in clutch of
Examples 4.5.7–4.5.8 (with its documented stand-ins) is used.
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
from drivetrain.io.clutch import clutch_to_dict, default_clutch, load_clutch


@click.command("clutch")
@click.argument("clutch_file", required=False, type=click.Path(dir_okay=False))
@click.option("-o", "--output", type=click.Path(dir_okay=False),
              help="Write an HTML report with tables and plots to this file.")
@click.option("--json", "as_json", is_flag=True, help="Print the results as JSON.")
def command(clutch_file, output, as_json):
    """Study a dry clutch (built-in Example 4.5.8 clutch if no file is given)."""
    check_output_path(output)
    inputs = load_clutch(clutch_file) if clutch_file else default_clutch()
    with naming(inputs.source):
        result = inputs.study().run().results
    html = None
    if output:
        from drivetrain.report.clutch import clutch_system_section
        from drivetrain.report.html import render

        section = clutch_system_section(result, source=inputs.source,
                                        plate=inputs.system.plate)
        html = render("Dry clutch study", [section], subtitle=inputs.source)
    if as_json:
        click.echo(dumps({"source": inputs.source, "inputs": clutch_to_dict(inputs),
                          "results": result}))
    else:
        from drivetrain.report.clutch import system_tables

        for title, cols, rows in system_tables(result):
            print_table(title, cols, rows)
    if html is not None:
        write_atomic(output, html)
        if not as_json:
            click.echo(f"report written to {output}")
