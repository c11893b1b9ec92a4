"""Command-line interface: ``drivetrain <command>``.

Each command lives in its own module of this package and is listed in
``COMMANDS``; the module defines a click command object named ``command``.
Bad input of any kind exits with status 2 and a one-line message, no
traceback, and writes no file.
"""

from __future__ import annotations

import sys

import click

from drivetrain import __version__
from drivetrain.cli._common import LazyGroup
from drivetrain.exceptions import DrivetrainError

#: ``(module name, command name)`` pairs; add a line per new command module.
COMMANDS = [
    ("clutch", "clutch"),
    ("design", "design"),
    ("examples", "examples"),
    ("gears", "gears"),
    ("library", "library"),
    ("planetary", "planetary"),
    ("simulate", "simulate"),
]


@click.group(cls=LazyGroup, commands=COMMANDS)
@click.version_option(__version__, prog_name="drivetrain")
def cli():
    """Design and simulate vehicle transmissions (Mashadi & Crolla, ch. 4)."""


def main(argv=None):
    """Entry point of the ``drivetrain`` console script."""
    try:
        cli.main(args=argv, prog_name="drivetrain", standalone_mode=False)
    except click.exceptions.Abort:
        click.echo("aborted", err=True)
        sys.exit(1)
    except click.ClickException as exc:
        # one line, like every other input error (``--help`` shows the usage)
        click.echo(f"error: {exc.format_message()}", err=True)
        sys.exit(2)
    except DrivetrainError as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(2)
    except OSError as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(2)
    sys.exit(0)
