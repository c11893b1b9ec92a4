"""Helpers shared by the command modules: JSON output, atomic writes, tables."""

from __future__ import annotations

import importlib
import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

import click


class LazyGroup(click.Group):
    """A click group whose commands live in modules imported only when used.

    `commands` lists ``(module name, command name)`` pairs; each module of
    ``drivetrain.cli`` defines a click command object named ``command``.
    """

    def __init__(self, *args, commands=(), **kwargs):
        super().__init__(*args, **kwargs)
        self.lazy_commands = commands

    def list_commands(self, ctx):
        # (alphabetical in --help, whatever order the commands were added in)
        return sorted(name for _, name in self.lazy_commands)

    def get_command(self, ctx, cmd_name):
        for module_name, name in self.lazy_commands:
            if name == cmd_name:
                return importlib.import_module(f"drivetrain.cli.{module_name}").command
        return None


@contextmanager
def naming(source):
    """Prefix any drivetrain error raised inside the block with `source` (a file).

    Errors found while a study runs (an infeasible design, a search limit)
    then name the file like the reader's errors do.
    """
    from drivetrain.exceptions import DrivetrainError

    try:
        yield
    except DrivetrainError as exc:
        msg = str(exc)
        if source and not msg.startswith(f"{source}:"):
            raise type(exc)(f"{source}: {msg}") from None
        raise


def dumps(obj) -> str:
    """JSON text of `obj` (:func:`drivetrain._results.jsonable`), indented, strict."""
    from drivetrain._results import jsonable

    return json.dumps(jsonable(obj), indent=2, allow_nan=False)


def write_atomic(path, text: str) -> Path:
    """Write `text` to `path` through a temporary file, so no partial file is left.

    A symbolic link is followed (its target is replaced, not the link), and an
    existing non-regular file such as ``/dev/null`` is written directly rather
    than replaced.
    """
    path = Path(os.path.realpath(path))
    if path.exists() and not path.is_file():
        if path.is_dir():
            raise OSError(f"output path {str(path)!r} is a directory")
        with open(path, "w", encoding="utf-8") as fh:  # a device or a pipe
            fh.write(text)
        return path
    directory = path.parent
    if not directory.is_dir():
        raise OSError(f"output directory {str(directory)!r} does not exist")
    try:
        fd, tmp = tempfile.mkstemp(
            dir=directory, prefix=f".{path.name}.", suffix=".tmp"
        )
    except OSError as exc:
        raise OSError(f"cannot write {str(path)!r}: {exc.strerror}") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def print_table(title, columns, rows):
    """Print a table to standard output with rich.

    Every text is shown literally: brackets in a name or a unit (``[km/h]``)
    are not read as rich markup, and ``:name:`` is not an emoji code.
    """
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    table = Table(title=Text(str(title)), title_justify="left")
    for col in columns:
        table.add_column(Text(str(col)),
                         justify="right" if col not in ("quantity",) else "left")
    for row in rows:
        table.add_row(*[Text(str(c)) for c in row])
    Console(width=max(100, Console().width)).print(table)


def check_output_path(path, option="-o/--output"):
    """Fail before any work when a report cannot be written to `path`.

    Raises OSError (the CLI's exit 2) when `path` is a directory or its
    directory does not exist or is not writable.
    """
    if not path:
        return
    p = Path(os.path.realpath(path))
    if p.is_dir():
        raise OSError(f"{option} {str(path)!r} is a directory")
    if p.exists() and not p.is_file():
        return  # a device or a pipe, written directly
    if not p.parent.is_dir():
        raise OSError(f"{option} {str(path)!r}: directory {str(p.parent)!r} does "
                      "not exist")
    if not os.access(p.parent, os.W_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise OSError(f"{option} {str(path)!r}: not writable")
