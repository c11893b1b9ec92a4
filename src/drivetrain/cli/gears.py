"""``drivetrain gears [BOX.toml] [--json]``: ranked tooth numbers of a manual box."""

from __future__ import annotations

import click

from drivetrain.cli._common import dumps, naming, print_table
from drivetrain.io.gears import box_from_dict, load_box

#: Box used when no file is given: a 5-speed layshaft box, helical 25°/20°.
DEFAULT_BOX = {
    "box": {
        "layout": "layshaft",
        "gear_ratios": [3.5, 2.1, 1.4, 1.0, 0.8],
        "pressure_angle_deg": 20.0,
        "helix_angle_deg": 25.0,
        "min_teeth": 14,
        "max_teeth": 60,
        "min_centre_distance_mm": 65.0,
        "max_ratio_error": 0.02,
        "max_candidates": 10,
    }
}


def _fmt_limit(x):
    return "any" if x == float("inf") else ("—" if x == 0 else f"{x:.0f}")


def _tables(as_json):
    from drivetrain.book.ex_4_4 import table_4_5, table_4_6

    t5, t6 = table_4_5(), table_4_6()
    if as_json:
        click.echo(dumps({
            "table_4_5": [{"pinion_teeth": r[0], "max_gear_teeth_20deg": r[1],
                           "max_gear_teeth_25deg": r[2]} for r in t5],
            "table_4_6": [{"helix_angle_deg": r[0], "min_pinion_teeth": list(r[1:])}
                          for r in t6],
        }))
        return
    print_table("Table 4.5: largest spur gear without interference (full depth)",
                ["pinion teeth", "gear teeth, 20°", "gear teeth, 25°"],
                [(r[0], _fmt_limit(r[1]), _fmt_limit(r[2])) for r in t5])
    print_table("Table 4.6: smallest helical pinion, normal pressure angle 20°",
                ["helix °", "n = 1", "n = 2", "n = 3", "n = 4", "n = 5", "any gear"],
                [(f"{r[0]:g}", *(f"{v:.0f}" for v in r[1:])) for r in t6])


def _pair(p):
    return "direct" if p is None else f"{p[0]}/{p[1]}"


@click.command("gears")
@click.argument("box_file", required=False, type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print the candidates as JSON.")
@click.option("--tables", is_flag=True,
              help="Print the interference limits (Tables 4.5 and 4.6) instead.")
def command(box_file, as_json, tables):
    """Rank tooth-number candidates of a box (built-in 5-speed box if no file)."""
    if tables:
        _tables(as_json)
        return
    source = box_file or "built-in default box"
    design = load_box(box_file) if box_file else box_from_dict(DEFAULT_BOX, source)
    with naming(source):
        result = design.run().results
    if as_json:
        click.echo(dumps(result))
        return
    n = len(result.target_ratios)
    cols = ["#", "m mm", "C mm", "N"]
    if result.layout == "layshaft":
        cols.append("input")
    cols += [f"g{i + 1}" for i in range(n)] + ["err %", "hunt"]
    rows = []
    for c in result.candidates:
        row = [c.rank, f"{c.module * 1e3:g}", f"{c.centre_distance * 1e3:.2f}",
               c.tooth_sum]
        if result.layout == "layshaft":
            row.append(_pair(c.input_pair))
        row += [f"{_pair(p)} {r:.2f}" if p else "direct"
                for p, r in zip(c.pairs, c.ratios, strict=True)]
        row += [f"{100 * c.worst_ratio_error:.2f}", c.hunting_pairs]
        rows.append(row)
    targets = ", ".join(f"{r:g}" for r in result.target_ratios)
    print_table(f"{result.layout} box, ratios {targets}: "
                f"{result.feasible_count} admissible of {result.examined} examined",
                cols, rows)
