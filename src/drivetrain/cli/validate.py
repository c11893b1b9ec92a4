"""``drivetrain validate [TABLE.csv] [--json] [-o report.html]``: the model against real cars."""

from __future__ import annotations

import click

from drivetrain.cli._common import check_output_path, dumps, write_atomic


def _print_table(title, columns, rows, keep=2):
    """A rich table whose first `keep` columns (split, group) never wrap or
    truncate; the score columns wrap their headers instead."""
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    table = Table(title=Text(str(title)), title_justify="left")
    for j, col in enumerate(columns):
        table.add_column(Text(str(col)), justify="left" if j < keep else "right",
                         no_wrap=j < keep, min_width=None)
    for row in rows:
        table.add_row(*[Text(str(c)) for c in row])
    Console(width=max(110, Console().width)).print(table)


def build_report(result) -> str:
    """The HTML report as a string (nothing written here)."""
    from drivetrain.report.html import render
    from drivetrain.report.validation import validation_sections

    return render("drivetrain validate", validation_sections(result),
                  subtitle="Full-throttle model (Mashadi & Crolla, sec. 4.3.4) "
                  "against published 0–100 km/h and top speeds of real cars.")


@click.command("validate")
@click.argument("table", required=False, type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True,
              help="Print every row, the scores and the assumptions as JSON.")
@click.option("-o", "--output", type=click.Path(dir_okay=False),
              help="Write an HTML report to this file.")
def command(table, as_json, output):
    """Predict 0–100 km/h and top speed of every car of TABLE (default: the
    bundled 101 European cars) and score them against the published figures."""
    from drivetrain.io.fleet import load_fleet
    from drivetrain.report.validation import (
        SCORE_COLUMNS,
        TARGET_COLUMNS,
        score_rows,
        target_rows,
    )
    from drivetrain.workflows.validation import FleetValidation

    check_output_path(output)
    fleet = load_fleet(table)
    result = FleetValidation(fleet).run().results
    html = build_report(result) if output else None
    if html is not None:
        write_atomic(output, html)
    if as_json:
        click.echo(dumps(result))
        return
    _print_table(f"Validation: {result.source} ({len(result.rows)} cars, "
                f"{len(result.skipped)} rows skipped)", SCORE_COLUMNS,
                score_rows(result))
    pl = result.power_law
    click.echo(f"power law fitted to these rows: t = {pl['a']:.3f}·(m/P)^{pl['b']:.3f}")
    for note in result.notes:
        click.echo(note)
    met = sum(bool(t["met"]) for t in result.targets)
    _print_table(f"Validation targets (issue 16): {met} of {len(result.targets)} met",
                 TARGET_COLUMNS, target_rows(result), keep=3)
    click.echo("chosen on the table (picked by trying them on these rows): "
               + "; ".join(result.chosen_on_table))
    click.echo("worst ten (0–100 km/h):")
    for w in result.worst:
        click.echo(f"  {w['id']:>8}  {w['error_0_100_pct']:+6.1f} %  {w['car']}: "
                   f"{w['likely_reason']}")
    if output:
        click.echo(f"report written to {output}")
