"""``drivetrain library [KIND] [--json]``: list the shipped reference data."""

from __future__ import annotations

import click

from drivetrain import library
from drivetrain.cli._common import dumps


@click.command("library")
@click.argument("kind", required=False)
@click.option("--json", "as_json", is_flag=True, help="Print the entries as JSON.")
def command(kind, as_json):
    """List the reference data: vehicles, engines, springs, plates, trains.

    KIND limits the list to one folder (vehicles, engines, springs, plates or
    trains). Each entry is a TOML file in the input-file format; its name is what
    drivetrain.library.vehicle(NAME), .engine(NAME), ... take, and a vehicle or
    train file can be given to the other commands as it is.
    """
    items = library.entries(kind)
    if as_json:
        click.echo(dumps([e.to_dict() for e in items]))
        return
    from importlib.resources import files

    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    table = Table(title="drivetrain reference library", title_justify="left")
    table.add_column("kind", no_wrap=True)
    table.add_column("name", no_wrap=True)
    table.add_column("title", overflow="fold")
    table.add_column("source", overflow="fold")
    for e in items:
        table.add_row(*(escape(x) for x in (e.kind, e.name, e.title, e.source)))
    Console(width=max(100, Console().width)).print(table)
    click.echo(f"files: {files(library.__name__)}/KIND/NAME.toml "
               "(--json lists each path)")
