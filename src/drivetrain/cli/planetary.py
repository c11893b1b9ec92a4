"""``drivetrain planetary [TRAIN.toml|NAME] [--json]``: shift table with ratios."""

from __future__ import annotations

import math

import click

from drivetrain import library
from drivetrain.cli._common import dumps, naming, print_table
from drivetrain.exceptions import InfeasibleDesignError
from drivetrain.io.gears import load_train
from drivetrain.planetary import ALTERNATIVES, planetary_tooth_candidates


def _design(ratio, alternative, planets, max_error, as_json):
    c = planetary_tooth_candidates(ratio, alternative, planets,
                                   max_ratio_error=max_error)
    if c["reason"]:
        raise InfeasibleDesignError(c["reason"])
    held, driving, output = ALTERNATIVES[alternative]
    n = min(10, c["sun_teeth"].size)
    rows = [(c["sun_teeth"][i], c["planet_teeth"][i], c["ring_teeth"][i],
             f"{c['ratio'][i]:.4f}", f"{100 * c['ratio_error'][i]:.2f}")
            for i in range(n)]
    if as_json:
        click.echo(dumps({k: v[:n] for k, v in c.items() if k != "reason"}))
        return
    print_table(f"simple set for ratio {ratio:g}: {held} held, {driving} in, "
                f"{output} out, {planets} planets",
                ["sun", "planet", "ring", "ratio", "error %"], rows)


@click.command("planetary")
@click.argument("train", required=False, default="zf_6hp26")
@click.option("--json", "as_json", is_flag=True, help="Print the table as JSON.")
@click.option("--all-pairs", is_flag=True,
              help="Also list every pair of engaged elements (lock-ups, free DOF).")
@click.option("--design", "design_ratio",
              type=click.FloatRange(min=-100, max=100), default=None,
              help="Instead: tooth numbers of one simple set for this ratio.")
@click.option("--alternative", type=click.IntRange(0, 5), default=0,
              help="Table 4.9 alternative for --design (0: ring held, sun in).")
@click.option("--planets", type=click.IntRange(1, 12), default=3,
              help="Equally spaced planets for --design.")
@click.option("--max-error", type=click.FloatRange(min=0, max=0.2), default=0.0,
              help="Largest relative ratio error for --design (0 to 0.2).")
def command(train, as_json, all_pairs, design_ratio, alternative, planets, max_error):
    """Shift-element table of a planetary train (file or built-in name).

    Built-in trains (``drivetrain library trains``): simpson_3speed,
    ravigneaux_4speed, zf_6hp26 (default).
    """
    if design_ratio is not None:
        _design(design_ratio, alternative, planets, max_error, as_json)
        return
    t = load_train(train)
    published = dict(t.published_ratios)
    with naming(train):
        states = t.shift_states()
    if as_json:
        data = {
            "train": t.name,
            "members": list(t.members),
            "gears": [dict(gear=g, published_ratio=published.get(g), **s.to_dict())
                      for g, s in states],
        }
        if all_pairs:
            data["pairs"] = [s.to_dict() for s in t.combinations(2)]
        click.echo(dumps(data))
        return
    names = [e.name for e in t.elements]
    rows = []
    for g, s in states:
        marks = ["●" if n in s.engaged else "" for n in names]
        pub = published.get(g)
        ratio = f"{s.ratio:.4f}" if math.isfinite(s.ratio) else s.status
        rows.append([g, *marks, ratio, "—" if pub is None else f"{pub:g}"])
    print_table(f"{t.name}: shift elements and ratios (input speed / output speed)",
                ["gear", *names, "ratio", "published"], rows)
    members = [m for m in t.members if m not in ("input", "output")]
    speed_rows = []
    for g, s in states:
        sp = getattr(s, "speeds", None) or {}
        # member speeds per unit input speed; rounding noise (1e-15) shown as 0
        speed_rows.append([g, *("—" if m not in sp or not math.isfinite(sp[m])
                                else f"{0.0 if abs(sp[m]) < 1e-12 else sp[m]:.4f}"
                                for m in members)])
    print_table(f"{t.name}: member speeds per unit input speed [-]", ["gear", *members],
                speed_rows)
    if all_pairs:
        rows = [["+".join(s.engaged), s.status,
                 f"{s.ratio:.4f}" if math.isfinite(s.ratio) else "—", s.message]
                for s in t.combinations(2)]
        print_table("every pair of engaged elements", ["engaged", "status", "ratio",
                                                       "note"], rows)
    if t.description:
        click.echo(t.description)
    if train not in library.names("trains") and not str(train).endswith(
            (".toml", ".json")):
        click.echo(f"built-in trains: {list(library.names('trains'))}")
