"""Command-line interface: ``drivetrain <command>``.

Each command lives in its own module of this package and is listed in
``COMMANDS``; the module defines a click command object named ``command``.
Bad input of any kind exits with status 2 and a one-line message, no
traceback, and writes no file.
"""

from __future__ import annotations

import sys
import warnings

import click

from drivetrain import __version__
from drivetrain.cli._common import LazyGroup
from drivetrain.exceptions import DrivetrainError, RangeWarning

#: ``(module name, command name)`` pairs; add a line per new command module.
COMMANDS = [
    ("clutch", "clutch"),
    ("converter", "converter"),
    ("cycle", "cycle"),
    ("cvt", "cvt"),
    ("design", "design"),
    ("examples", "examples"),
    ("gears", "gears"),
    ("library", "library"),
    ("optimize", "optimize"),
    ("planetary", "planetary"),
    ("schedule", "schedule"),
    ("serve", "serve"),
    ("simulate", "simulate"),
    ("validate", "validate"),
    ("synchronizer", "synchronizer"),
]


@click.group(cls=LazyGroup, commands=COMMANDS)
@click.version_option(__version__, prog_name="drivetrain")
@click.option(
    "--resource-factor",
    type=click.FloatRange(min=0, min_open=True, max=1e6),
    default=1.0,
    show_default=True,
    help="Multiply every resource limit (tooth-search size, launch steps, sweep "
    "size) by this factor.",
)
@click.pass_context
def cli(ctx, resource_factor):
    """Design and simulate vehicle transmissions (Mashadi & Crolla, ch. 4)."""
    from drivetrain.schemas._limits import resource_factor as scaled

    ctx.with_resource(scaled(resource_factor))


def _one_line(message) -> str:
    """A message on one line: line breaks in names shown as ``\\n``."""
    return str(message).replace("\r", "\\r").replace("\n", "\\n")


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """Range and design warnings as one line on stderr; others as Python shows them."""
    if issubclass(category, RangeWarning):
        click.echo(f"warning: {_one_line(message)}", err=True)
    else:
        _python_showwarning(message, category, filename, lineno, file, line)


_python_showwarning = warnings.showwarning


def _note(text):
    """A notice (the kernels compiling, :mod:`drivetrain._numba`) as one
    ``note: ...`` line on stderr."""
    click.echo(f"note: {_one_line(text)}", err=True)


def main(argv=None):
    """Entry point of the ``drivetrain`` console script."""
    from drivetrain import _numba

    hook, _numba.notice_hook = _numba.notice_hook, _note
    try:
        _main_warned(argv)
    finally:
        _numba.notice_hook = hook


def _main_warned(argv):
    with warnings.catch_warnings():
        warnings.simplefilter("always", RangeWarning)
        warnings.showwarning = _show_warning
        _main(argv)


def _main(argv):
    try:
        cli.main(args=argv, prog_name="drivetrain", standalone_mode=False)
    except click.exceptions.Abort:
        click.echo("aborted", err=True)
        sys.exit(1)
    except click.ClickException as exc:
        # one line, like every other input error (``--help`` shows the usage)
        click.echo(f"error: {_one_line(exc.format_message())}", err=True)
        sys.exit(2)
    except DrivetrainError as exc:
        click.echo(f"error: {_one_line(exc)}", err=True)
        sys.exit(2)
    except OSError as exc:
        click.echo(f"error: {_one_line(exc)}", err=True)
        sys.exit(2)
    sys.exit(0)
