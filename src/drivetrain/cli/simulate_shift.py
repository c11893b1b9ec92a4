"""``drivetrain simulate shift [SHIFT.toml]``: one clutch-to-clutch shift, its plots.

The lead owns the ``simulate`` group; this module provides the click command
object ``command`` (name ``shift``).
"""

from __future__ import annotations

import click

from drivetrain.cli._common import check_output_path, dumps, print_table, write_atomic
from drivetrain.exceptions import DrivetrainError

DEFAULT_SOURCE = "built-in default shift (tuned DCT 1-2 upshift of the default car)"


def run_shift(path=None, quality_map=False):
    """Load a shift file (or the default) and simulate: ``(inputs, result)``."""
    from dataclasses import replace

    from drivetrain.io.shift import default_shift_dict, load_shift, shift_from_dict

    if path is None:
        inputs = shift_from_dict(default_shift_dict(), DEFAULT_SOURCE)
    else:
        inputs = load_shift(path)
    study = inputs.study
    amt = type(study).__name__ == "AmtShiftStudy"
    if quality_map and amt:
        raise click.UsageError(f"--map: the quality map is of a clutch-to-clutch "
                               f"upshift; {inputs.source} is an AMT shift")
    if quality_map and study.quality_map is None:
        from drivetrain.schemas.shift import MapSchema, ShiftFile, study_keywords

        if not study.upshift:
            raise click.UsageError("--map: the quality map is of an upshift; "
                                   f"{inputs.source} is a downshift")
        qm = study_keywords(ShiftFile(map=MapSchema()))["quality_map"]
        study = replace(study, quality_map=qm)
    try:
        result = study.run()
    except DrivetrainError as exc:
        raise type(exc)(f"{inputs.source}: {exc}") from None
    return inputs, result


def build_report(inputs, result) -> str:
    """The HTML report as a string (nothing written here)."""
    from drivetrain.report import shift as rshift
    from drivetrain.report.html import render

    sections = [rshift.inputs_section(inputs.data, inputs.source)]
    if _is_amt(result):
        from drivetrain.report.shift_amt import amt_sections

        sections += amt_sections(result)
        return render("drivetrain simulate shift", sections,
                      subtitle="AMT shift after Mashadi & Crolla, Vehicle Powertrain "
                      "Systems (2012), sec. 4.6.2.")
    sections += rshift.shift_sections(result)
    return render("drivetrain simulate shift", sections,
                  subtitle="Clutch-to-clutch shift after Mashadi & Crolla, Vehicle "
                  "Powertrain Systems (2012), sec. 4.6.3. Equations cited by number.")


def _is_amt(result) -> bool:
    return getattr(result, "transmission", None) == "amt"


@click.command("shift")
@click.argument("shift_file", required=False, type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True,
              help="Print the result (summary, events, histories) as JSON.")
@click.option("-o", "--output", type=click.Path(dir_okay=False),
              help="Write an HTML report (with the plots) to this file.")
@click.option("--map", "quality_map", is_flag=True,
              help="Also run the shift-quality map (ramp time × overlap × throttle; "
              "the file's [map] table, else 10 × 10 × 10).")
@click.option("--no-history", is_flag=True, help="Leave time histories out of --json.")
def command(shift_file, as_json, output, quality_map, no_history):
    """Simulate one shift from SHIFT_FILE (default: a tuned DCT 1-2 upshift; an AMT
    shift with kind = "amt")."""
    from drivetrain.report.shift import FAULT_LABELS, map_rows, summary_rows

    check_output_path(output)
    inputs, result = run_shift(shift_file, quality_map)
    if output:
        write_atomic(output, build_report(inputs, result))
    if _is_amt(result):
        _print_amt(inputs, result, as_json, no_history, output)
        return
    if as_json:
        d = result.to_dict()
        if no_history:
            d["shift"] = {k: v for k, v in d["shift"].items()
                          if k not in type(result.shift).TABLE_FIELDS}
        click.echo(dumps({"source": inputs.source, "inputs": inputs.data, "result": d}))
        return
    print_table("Clutch-to-clutch shift", ["quantity", "value", "unit"],
                summary_rows(result))
    for f in result.shift.faults:
        click.echo(f"  fault: {FAULT_LABELS.get(f, f)}")
    if result.quality_map is not None:
        print_table("Shift-quality map", ["quantity", "value", "unit"], map_rows(result))
    if output:
        click.echo(f"report written to {output}")


def _print_amt(inputs, result, as_json, no_history, output):
    """Terminal or JSON output of an AMT shift."""
    from drivetrain.report.shift_amt import amt_phase_rows, amt_summary_rows

    if as_json:
        d = result.to_dict()
        if no_history:
            d.pop("history", None)
        click.echo(dumps({"source": inputs.source, "inputs": inputs.data, "result": d}))
        return
    print_table("AMT shift", ["quantity", "value", "unit"], amt_summary_rows(result))
    print_table("Phases (from the command)", ["phase", "start [s]", "end [s]"],
                amt_phase_rows(result))
    if output:
        click.echo(f"report written to {output}")
