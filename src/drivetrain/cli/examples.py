"""``drivetrain examples``: the chapter's worked examples beside the book's values."""

from __future__ import annotations

import click

from drivetrain.book import all_records
from drivetrain.cli._common import dumps, print_table


def _fmt(x):
    if x is None:
        return "—"
    return f"{x:.5g}"


@click.command("examples")
@click.option("--json", "as_json", is_flag=True, help="Print records as JSON.")
@click.option(
    "--only", multiple=True, help="Only examples whose number starts with this."
)
def command(as_json, only):
    """Recompute the chapter's worked examples and compare with the book."""
    records = all_records()
    if only:
        records = [r for r in records if any(r.example.startswith(o) for o in only)]
        if not records:
            from drivetrain.exceptions import ParameterError

            numbers = sorted({r.example.split()[0] for r in all_records()})
            raise ParameterError(
                f"--only {' '.join(only)}: no example number starts with it; the "
                f"examples are {', '.join(numbers[:6])} … {numbers[-1]}")
    if as_json:
        click.echo(dumps([r.to_dict() for r in records]))
        return
    rows = []
    for r in records:
        d = r.rel_diff
        rows.append(
            (
                r.example,
                r.quantity,
                _fmt(r.value),
                _fmt(r.book),
                r.unit,
                "—" if d is None else f"{100 * d:+.2f} %",
            )
        )
    print_table(
        "Chapter 4 worked examples",
        ["example", "quantity", "drivetrain", "book", "unit", "diff"],
        rows,
    )
    notes = [(r.example, r.quantity, r.note) for r in records if r.note]
    for ex, q, n in notes:
        click.echo(f"  {ex} {q}: {n}")
