"""Report section and text tables of a shift schedule (Fig. 4.85)."""

from __future__ import annotations

import math

from drivetrain.report.html import Section
from drivetrain.units import KPH


def _kph(x):
    return "—" if not math.isfinite(x) else f"{x / KPH:.1f}"


def schedule_tables(results):
    """(title, columns, rows) of the lines, the lock-up and the gear set."""
    s = results.schedule
    th = [f"θ={t:g}" for t in s.throttle]
    rows = []
    for i, (up, dn) in enumerate(zip(s.upshift, s.downshift, strict=True)):
        rows.append([f"{i + 1}→{i + 2} up", *map(_kph, up)])
        rows.append([f"{i + 2}→{i + 1} down", *map(_kph, dn)])
    out = [(f"shift lines {s.name} [km/h]", ["line", *th], rows)]
    lk = [[f"gear {g + 1} lock", *map(_kph, a)] for g, a in enumerate(s.lockup)
          if all(math.isfinite(x) for x in a)]
    lk += [[f"gear {g + 1} unlock", *map(_kph, a)] for g, a in enumerate(s.unlock)
           if all(math.isfinite(x) for x in a)]
    if lk:
        out.append(("converter lock-up lines [km/h]", ["line", *th], lk))
    box = results.automatic
    if box is not None and box.gears:
        rows = [[g.label, "+".join(g.engaged), f"{g.ratio:.4f}", f"{g.efficiency:.4f}",
                 ", ".join(f"{k} {v:+.3f}" for k, v in g.element_torques.items())]
                for g in box.gears]
        out.append((f"gear set {box.train.name} (mesh efficiency {box.mesh_efficiency:g})",
                    ["gear", "applied", "ratio", "efficiency",
                     "element torque / input torque"], rows))
        rows = [[f"{c.from_gear}→{c.to_gear}", "+".join(c.off_going) or "—",
                 "+".join(c.on_coming) or "—", c.kind] for c in box.changes()]
        out.append(("shifts: off-going and on-coming elements",
                    ["shift", "off-going", "on-coming", "swap"], rows))
    kd = "off" if s.kickdown_throttle is None else f"throttle ≥ {s.kickdown_throttle:g}"
    out.append(("checks passed", ["check"], [[c] for c in results.checks]
                + [[f"kick-down: {kd}"]]))
    return out


def schedule_section(results, source: str = "") -> Section:
    """HTML section: the shift map, the lines, the gear set and the checks."""
    from drivetrain.plotting.schedule import plot_shift_map

    sec = Section("Shift schedule (Fig. 4.85)")
    part = ("part throttle on economy lines (upshift where the next gear burns "
            "less fuel for the same wheel power, by the engine's fuel map and the "
            "converter's operating point)"
            if getattr(results, "part_throttle_rule", None) == "economy" else
            "part throttle along an engine-speed line rising with throttle")
    how = ("generated: full throttle at the crossing of successive tractive-force "
           f"curves, {part}, downshift by a hysteresis fraction" if results.generated
           else f"read from {source}")
    sec.text(f"Up- and downshift lines over throttle per gear pair, {how}.")
    sec.figure(plot_shift_map(results.schedule), "Shift map")
    for title, cols, rows in schedule_tables(results):
        sec.table(cols, rows, caption=title)
    return sec
