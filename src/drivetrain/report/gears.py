"""Report section: tooth numbers for the designed gearbox ratios (chapter 4.4.1)."""

from __future__ import annotations

from drivetrain.report.html import Section
from drivetrain.units import DEG, MM


def _pair(p):
    return "direct" if p is None else f"{p[0]}/{p[1]}"


def tooth_section(run) -> Section:
    """Section with the best tooth-number candidates of a tooth-number search.

    Parameters
    ----------
    run : ToothNumbersRun
        The search and its options
        (:func:`drivetrain.workflows.project.tooth_numbers`); an infeasible
        search gives a section that states which limit excluded everything.
    """
    ratios = list(run.gear_ratios)
    layout, modules = run.layout, run.modules
    sec = Section(f"Tooth numbers ({layout} box)")
    sec.text(
        f"Gear ratios {', '.join(f'{r:.3f}' for r in ratios)}; helix angle "
        f"{run.helix_angle / DEG:g}°, pressure angle {run.pressure_angle / DEG:g}°, "
        f"modules {min(modules) / MM:g}–{max(modules) / MM:g} mm, {run.min_teeth}–"
        f"{run.max_teeth} teeth, ratio error ≤ {100 * run.max_ratio_error:g} %, "
        f"centre distance ≥ {run.min_centre_distance / MM:g} mm. Every pair shares one "
        "centre distance (Eq. 4.85); interference limits Eqs. (4.80)–(4.82)."
    )
    res = run.results
    if res is None:
        sec.text(f"No tooth numbers found: {run.error}")
        return sec
    cols = ["rank", "module [mm]", "centre distance [mm]", "tooth sum"]
    if layout == "layshaft":
        cols.append("input pair")
    cols += [f"gear {i + 1}" for i in range(len(ratios))] + ["worst error [%]"]
    rows = []
    for c in res.candidates:
        row = [c.rank, f"{c.module / MM:g}", f"{c.centre_distance / MM:.2f}",
               c.tooth_sum]
        if layout == "layshaft":
            row.append(_pair(c.input_pair))
        row += [f"{_pair(p)} ({r:.3f})" for p, r in zip(c.pairs, c.ratios,
                                                          strict=True)]
        row.append(f"{100 * c.worst_ratio_error:.2f}")
        rows.append(row)
    sec.table(cols, rows, caption=f"{res.feasible_count} admissible combinations of "
                                  f"{res.examined} examined, smallest box first")
    return sec
