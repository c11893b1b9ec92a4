"""Section 4.4: interference limits, Examples 4.4.1–4.4.4 and Problem 4.16.

The chapter's equations and most of its numbers were stripped from our copy;
surviving numbers (45 teeth for a 15-tooth 20° pinion, the 18- and 12-tooth
limits, the 15-tooth pinion of Example 4.4.1, the multipliers 2.25 and 4.2)
are the book values here. Everything else is recomputed and printed with
``book=None``.
"""

from __future__ import annotations

import math

import numpy as np

from drivetrain.book import ExampleRecord
from drivetrain.gear_teeth import (
    maximum_gear_teeth,
    minimum_pinion_teeth,
    smallest_common_tooth_sum,
)
from drivetrain.planetary import (
    carrier_speed,
    planetary_tooth_candidates,
    reverse_ratio_from_first,
    second_ratio_from_first,
)
from drivetrain.units import DEG, MM
from drivetrain.workflows.tooth_design import ToothNumberDesign


def table_4_5(pinion_teeth=range(10, 19), pressure_angles_deg=(20.0, 25.0)):
    """Generated Table 4.5: largest spur gear per pinion, per pressure angle.

    Returns a list of rows ``(N_P, N_G,max at each angle …)``; ``inf`` means
    any gear.
    """
    n_p = np.asarray(list(pinion_teeth), dtype=float)
    cols = [maximum_gear_teeth(n_p, a * DEG) for a in pressure_angles_deg]
    return [tuple([int(n_p[i])] + [float(c[i]) for c in cols]) for i in range(n_p.size)]


def table_4_6(helix_angles_deg=(0, 10, 15, 20, 25, 30, 35, 40),
              mesh_ratios=(1, 2, 3, 4, 5, math.inf)):
    """Generated Table 4.6: smallest helical pinion, normal pressure angle 20°.

    Rows ``(helix angle [deg], N_P,min for each mesh ratio …)``; the last
    column (``inf``) is the pinion that meshes with any gear.
    """
    rows = []
    for psi in helix_angles_deg:
        vals = minimum_pinion_teeth(np.asarray(mesh_ratios, dtype=float),
                                    20 * DEG, psi * DEG)
        rows.append(tuple([float(psi)] + [float(v) for v in vals]))
    return rows


def _split(r0, r1, minimum):
    n = smallest_common_tooth_sum([r0, r1], minimum_teeth=minimum)
    p0, p1 = n / (1 + r0), n / (1 + r1)
    return n, round(p0), round(n - p0), round(p1), round(n - p1)


def _interference():
    return [
        ExampleRecord("4.4", "largest gear for a 15-tooth 20° spur pinion",
                      maximum_gear_teeth(15, 20 * DEG), 45, "teeth", 0.0),
        ExampleRecord("4.4", "smallest 20° spur pinion for any gear",
                      minimum_pinion_teeth(math.inf, 20 * DEG), 18, "teeth", 0.0),
        ExampleRecord("4.4", "smallest 25° spur pinion for any gear",
                      minimum_pinion_teeth(math.inf, 25 * DEG), 12, "teeth", 0.0),
        ExampleRecord("4.4", "Table 4.5: largest gear, 14-tooth 20° pinion",
                      maximum_gear_teeth(14, 20 * DEG), None, "teeth",
                      note="Table 4.5 did not survive; Shigley Sec. 13-7 gives 26"),
        ExampleRecord("4.4", "Table 4.5: largest gear, 16-tooth 20° pinion",
                      maximum_gear_teeth(16, 20 * DEG), None, "teeth",
                      note="Shigley Sec. 13-7 gives 101"),
        ExampleRecord("4.4", "Table 4.6: smallest pinion, any gear, ψ = 25°",
                      minimum_pinion_teeth(math.inf, 20 * DEG, 25 * DEG), None,
                      "teeth", note="Table 4.6 did not survive; limit used in "
                      "Example 4.4.1"),
    ]


def _example_4_4_1():
    lim = minimum_pinion_teeth(math.inf, 20 * DEG, 25 * DEG)  # 14 at 25° helix
    out = []
    n, p0, g0, p1, g1 = _split(1.25, 3.2, lim)
    note1 = ("row 1 of Table 4.7: 1 + n0 = 2.25 and 1 + n1 = 4.2 (the book's "
             "'multipliers'); the smallest common N is their least common multiple")
    out += [
        ExampleRecord("4.4.1", "row 1 (1.25 × 3.2): 1 + n0", 1 + 1.25, 2.25, "-", 0.0),
        ExampleRecord("4.4.1", "row 1 (1.25 × 3.2): 1 + n1", 1 + 3.2, 4.2, "-", 0.0),
        ExampleRecord("4.4.1", "row 1: tooth sum N", n, None, "teeth", note=note1),
        ExampleRecord("4.4.1", "row 1: input pinion N_P0", p0, None, "teeth"),
        ExampleRecord("4.4.1", "row 1: layshaft gear N_G0", g0, None, "teeth"),
        ExampleRecord("4.4.1", "row 1: 1st-gear pinion N_P1", p1, 15, "teeth", 0.0,
                      note="text: 'teeth number of 15 is permissible'"),
        ExampleRecord("4.4.1", "row 1: 1st-gear output gear N_G1", g1, None, "teeth"),
    ]
    for label, (r0, r1) in (("row 2 stand-in (1.6 × 2.5)", (1.6, 2.5)),
                            ("row 3 stand-in (2 × 2)", (2.0, 2.0))):
        n, p0, g0, p1, g1 = _split(r0, r1, lim)
        out.append(ExampleRecord(
            "4.4.1", f"{label}: tooth sum N", n, None, "teeth",
            note=f"rows 2–3 of Tables 4.7/4.8 did not survive; stand-in split gives "
                 f"{p0}/{g0} and {p1}/{g1} (min {lim:.0f} teeth, Eq. 4.80)"))
    d = ToothNumberDesign(gear_ratios=(4.0,), layout="layshaft",
                          pressure_angle=20 * DEG, helix_angle=25 * DEG,
                          modules=(1 * MM,), min_teeth=int(lim), max_teeth=80,
                          max_ratio_error=0.0, max_candidates=5).run()
    b = d.results.best
    out.append(ExampleRecord(
        "4.4.1", "exhaustive search: smallest tooth sum for ratio 4 exactly",
        b.tooth_sum, None, "teeth",
        note=f"input pair {b.input_pair}, 1st pair {b.pairs[0]}; every split "
             f"examined, min {lim:.0f} teeth (25° helix)"))
    return out


def _example_4_4_2():
    # 30 + 2·20 = 70 ≠ 80: the data break Eq. (4.99); Eq. (4.94) taken literally
    import warnings

    from drivetrain.exceptions import RangeWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RangeWarning)
        a = carrier_speed(100.0, 50.0, 30, 80, 20)
        b = carrier_speed(100.0, -50.0, 30, 80, 20)
    a_alt = carrier_speed(100.0, 50.0, 30, 80)
    b_alt = carrier_speed(100.0, -50.0, 30, 80)
    note = ("Eq. (4.94) with 2(N_S + N_P) = 100; the data break N_R = N_S + 2N_P "
            "(70 ≠ 80); with N_S + N_R = 110 instead: {} rpm")
    return [
        ExampleRecord("4.4.2", "(a) carrier speed, sun and ring clockwise", a,
                      None, "rpm", note=note.format(f"{a_alt:.2f}")),
        ExampleRecord("4.4.2", "(b) carrier speed, ring counter-clockwise", b,
                      None, "rpm", note=note.format(f"{b_alt:.2f}")),
    ]


def _example_4_4_3():
    return [
        ExampleRecord("4.4.3", "second ratio for first ratio 4",
                      second_ratio_from_first(4.0), None, "-",
                      note="Eq. (4.98): n2 = n1/(n1 − 1)"),
        ExampleRecord("4.4.3", "third (reverse) ratio for first ratio 4",
                      reverse_ratio_from_first(4.0), None, "-",
                      note="n3 = 1 − n1"),
    ]


def _example_4_4_4():
    n3 = reverse_ratio_from_first(3.4)
    from fractions import Fraction

    q = Fraction((-n3 - 1) / 2).limit_denominator(100)  # N_P / N_S = 7/10
    exact = {"sun_teeth": [q.denominator], "planet_teeth": [q.numerator],
             "ring_teeth": [q.denominator + 2 * q.numerator]}
    design = planetary_tooth_candidates(3.4, planet_count=3, min_teeth=13)
    s, p, r = (int(design[k][0]) for k in ("sun_teeth", "planet_teeth", "ring_teeth"))
    return [
        ExampleRecord("4.4.4", "third ratio for first ratio 3.4", n3, None, "-"),
        ExampleRecord("4.4.4", "N_R / N_S", -n3, None, "-"),
        ExampleRecord("4.4.4", "N_P / N_S (from N_R = N_S + 2N_P)", (-n3 - 1) / 2,
                      None, "-"),
        ExampleRecord("4.4.4", "smallest exact set: sun teeth",
                      float(exact["sun_teeth"][0]), None, "teeth",
                      note=f"planet {exact['planet_teeth'][0]}, ring "
                           f"{exact['ring_teeth'][0]} (no interference or assembly "
                           "limit); the book's 'first choice' did not survive"),
        ExampleRecord("4.4.4", "3 planets, ≥ 13 teeth: sun teeth", s, None, "teeth",
                      note=f"planet {p}, ring {r}: smallest set free of interference "
                           "(20°) that assembles with 3 equally spaced planets"),
    ]


def _problem_4_16():
    out = []
    best = None
    for label, split in (("1.75 × 2.2", (1.75, 2.2)), ("1.925 × 2", (1.925, 2.0))):
        d = ToothNumberDesign(gear_ratios=split, layout="transaxle",
                              pressure_angle=20 * DEG, helix_angle=0.0,
                              modules=tuple((1.0 + 0.25 * i) * MM for i in range(17)),
                              min_teeth=12, max_teeth=200,
                              min_centre_distance=100 * MM + 1e-9,
                              max_ratio_error=0.0, max_candidates=3).run()
        c = d.results.best
        (p0, g0), (p1, g1) = c.pairs
        out.append(ExampleRecord(
            "P4.16", f"option {label}: centre distance", c.centre_distance / MM, None,
            "mm", note=f"input {p0}/{g0}, output {p1}/{g1}, module "
                       f"{c.module / MM:g} mm (spur 20°, exact ratios, C > 100 mm)"))
        if best is None or c.centre_distance < best[1]:
            best = (label, c.centre_distance)
    out.append(ExampleRecord("P4.16", f"best option ({best[0]}): centre distance",
                             best[1] / MM, None, "mm"))
    return out


def records() -> list[ExampleRecord]:
    """All records of section 4.4."""
    return (_interference() + _example_4_4_1() + _example_4_4_2()
            + _example_4_4_3() + _example_4_4_4() + _problem_4_16())
