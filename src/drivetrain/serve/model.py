"""What the design page shows, from the workflow that ``drivetrain design`` runs.

:func:`evaluate` takes the form's values, builds the vehicle file's dict
(:func:`drivetrain.serve.form.file_dict`), validates it with the file reader's
schema (:func:`drivetrain.schemas.vehicle.inputs_from_dict`, limits and
cross-key rules included) and runs
:class:`~drivetrain.workflows.project.DesignProject` through
:func:`drivetrain.io.vehicle.project_from_inputs`, exactly as ``drivetrain
design`` does. Ratios typed per gear replace the designed gearbox ratios (the
final drive stays the design's); the design then runs with those ratios as its
spacing, so every diagram and measure is the workflow's own. The rest of this
module formats: table rows, the TOML file and the HTML report.
"""

from __future__ import annotations

import json
import threading
import warnings
from collections import OrderedDict
from dataclasses import dataclass, replace

import numpy as np

from drivetrain.components import Gearbox
from drivetrain.exceptions import DrivetrainError, RangeWarning
from drivetrain.progression import spaced_ratios
from drivetrain.schemas._checks import _bad, _relation
from drivetrain.schemas._limits import check_value
from drivetrain.schemas._source import remember_data
from drivetrain.serve.form import MAX_GEARS, SOURCE, file_dict
from drivetrain.units import DEG, KPH, RPM

#: Longest wait for the one computation slot before a request is refused. [s]
BUSY_TIMEOUT = 20.0
#: Evaluations kept (a pinned design and the recent states of the form).
CACHE_SIZE = 32

_LOCK = threading.Lock()
_CACHE: OrderedDict = OrderedDict()


class ServerBusyError(DrivetrainError):
    """Another computation held the server longer than :data:`BUSY_TIMEOUT`."""


@dataclass(frozen=True)
class OverriddenSpacing:
    """A spacing method with some gears' ratios given (a ``spacing`` callable).

    The named method spaces the gears between the design's lowest and highest
    ratios (``progression.spaced_ratios``); gear ``i`` with a ratio in
    `overrides` gets ``overrides[i] × final_drive_ratio`` instead.

    Parameters
    ----------
    spacing : str
        Registered spacing method.
    params : tuple of (str, object)
        Its parameters (progression_factor, …) as the design passes them.
    overrides : tuple of float or None
        Gearbox ratio per gear, None where the design's spacing applies. [-]
    final_drive_ratio : float
        Final drive of the design. [-]
    """

    spacing: str
    params: tuple
    overrides: tuple
    final_drive_ratio: float

    def __call__(self, lowest, highest, number_of_gears):
        out = np.array(spaced_ratios(lowest, highest, number_of_gears, self.spacing,
                                     **dict(self.params)), dtype=float)
        for i, ratio in enumerate(self.overrides[:number_of_gears]):
            if ratio is not None:
                out[i] = ratio * self.final_drive_ratio
        return out

    @property
    def __name__(self):  # shown in the workflow's messages and plot titles
        return str(self)

    def __str__(self):
        gears = ", ".join(str(i + 1) for i, r in enumerate(self.overrides) if r is not None)
        return f"{self.spacing} spacing, gear {gears} set"


_SPACING_PARAMS = ("progression_factor", "two_level_speed_ratio", "relative_low_speeds",
                   "locus_slope")


@dataclass(frozen=True)
class Evaluation:
    """One state of the page: inputs, the design project's result, the overrides.

    Attributes
    ----------
    file_tables : dict
        The vehicle file's dict the form gave (unit-suffixed keys).
    inputs : DesignInputs
        The validated SI inputs; with overrides, ``inputs.gearbox`` holds the
        ratios used (the file's ``[gearbox]`` table on download).
    project : DesignProjectResult
        What ``drivetrain design`` computes for the inputs (``full=True``).
    overrides : tuple of float or None
        The gearbox ratios typed per gear (None: designed). [-]
    warnings : tuple of str
        Range and design warnings, one line each.
    """

    file_tables: dict
    inputs: object
    project: object
    overrides: tuple
    warnings: tuple


def parse_overrides(values, number_of_gears: int) -> tuple:
    """Per-gear gearbox ratios of the form (None where blank), checked like
    ``gearbox.gear_ratios`` of a file (range of :data:`LIMITS`)."""
    out = []
    for i, x in enumerate(list(values or [])[:MAX_GEARS]):
        if x is None or x == "":
            out.append(None)
            continue
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            raise _bad(SOURCE, f"gearbox.gear_ratios[{i}]", x, "must be a number")
        check_value(SOURCE, f"gearbox.gear_ratios[{i}]", "gearbox.gear_ratios", x)
        out.append(float(x))
    out = out[:number_of_gears]
    while out and out[-1] is None:
        out.pop()
    return tuple(out)


def _ratio_order_error(overrides, box, i):
    """The error of gearbox ratio `i` not below ratio ``i - 1``, as a file's
    [gearbox] rule names it: both keys, a typed ratio as typed (the form's
    value, kept by :func:`evaluate`), a designed one to 6 digits."""
    def shown(j):
        typed = j < len(overrides) and overrides[j] is not None
        return box[j] if typed else float(f"{box[j]:.6g}")

    designed = [f"gear {j + 1}" for j in (i, i - 1)
                if j >= len(overrides) or overrides[j] is None]
    why = f"; {' and '.join(designed)} as designed" if designed else ""
    return _relation(SOURCE, f"gearbox.gear_ratios[{i}]", shown(i), "must be below",
                     f"gearbox.gear_ratios[{i - 1}]", shown(i - 1),
                     f" (the gear before it{why})")


def _run(inputs, file_tables, overrides, full=True):
    from functools import partial

    from drivetrain.io.vehicle import project_from_inputs
    from drivetrain.schemas._base import build
    from drivetrain.schemas._checks import check_top_speed
    from drivetrain.workflows.project import DesignProject

    if not overrides:
        project = project_from_inputs(inputs, SOURCE, full=full)
    else:
        designed = project_from_inputs(inputs, SOURCE, full=False).run().results
        nf = designed.ratio_design.final_drive_ratio
        box = [designed.ratio_design.gearbox_ratios[i] if x is None else x
               for i, x in enumerate(overrides)]
        box += list(designed.ratio_design.gearbox_ratios[len(box):])
        for i in range(1, len(box)):  # the rule of a file's [gearbox] table
            if not box[i] < box[i - 1]:
                raise _ratio_order_error(overrides, box, i)
        d = inputs.design
        spacing = OverriddenSpacing(
            d.get("spacing", "geometric"),
            tuple((k, d[k]) for k in _SPACING_PARAMS if k in d), overrides, nf)
        design = {**d, "spacing": spacing, "final_drive_ratio": nf}
        factory = partial(DesignProject, source=SOURCE, inputs=file_tables, full=full)
        project = build(factory, SOURCE, "design", None, vehicle=inputs.vehicle,
                        engine=inputs.engine, road=inputs.road, design=design)
    try:
        result = project.run().results
        if not full:
            result = replace(result, performance=_performance(project, result))
    except DrivetrainError as exc:
        msg = str(exc)
        raise type(exc)(msg if msg.startswith(f"{SOURCE}:") else f"{SOURCE}: {msg}") \
            from None
    r = result.ratio_design
    check_top_speed(max(r.top_speed, r.max_top_speed), SOURCE)
    if overrides:
        gearbox = Gearbox(tuple(float(x) for x in r.gearbox_ratios), r.final_drive_ratio)
        inputs = replace(inputs, gearbox=gearbox)
    return inputs, result


def _performance(project, result):
    """The full-throttle run of a project that ran with ``full=False``: the step
    :meth:`DesignProject.run` takes first with ``full=True``, with its arguments."""
    from drivetrain.components.powertrain import Powertrain
    from drivetrain.workflows.project import performance_run

    gearbox = result.ratio_design.gearbox()
    return performance_run(project.vehicle, Powertrain(project.engine, gearbox),
                           project.road)


def evaluate(values: dict, source_kind: str = "engine", overrides=(),
             full: bool = True) -> Evaluation:
    """Validate the form's `values` and run the design project (cached, one at a time).

    Parameters
    ----------
    values : dict
        Form values by ``table.key`` (:data:`drivetrain.serve.form.BY_NAME`).
    source_kind : {'engine', 'motor'}
        Torque-source table.
    overrides : sequence of float or None
        Gearbox ratio per gear that replaces the designed one. [-]
    full : bool, default True
        The whole project of ``drivetrain design`` (tooth numbers, clutch,
        cycle fuel: the report's later sections). False runs the ratio design
        and its full-throttle run only, the same steps with the same
        arguments (what the tables and diagrams show), and leaves the later
        sections None; a full evaluation in the cache serves it too.

    Raises
    ------
    InputFileError, InfeasibleDesignError, ParameterError
        One line naming the form key, the value and the rule.
    ServerBusyError
        If another computation holds the server too long.
    """
    from drivetrain.schemas.vehicle import inputs_from_dict

    tables = file_dict(values, source_kind)
    keys = [json.dumps([tables, list(overrides or ()), f], sort_keys=True, default=str)
            for f in (True, False)][:1 if full else 2]
    key = keys[-1]
    if not _LOCK.acquire(timeout=BUSY_TIMEOUT):
        raise ServerBusyError(f"{SOURCE}: the server is busy; try again")
    try:
        for k in keys:
            if k in _CACHE:
                _CACHE.move_to_end(k)
                return _CACHE[k]
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", RangeWarning)
            inputs = inputs_from_dict(tables, SOURCE)
            # messages about a typed ratio show it as the form gave it
            remember_data(SOURCE, {**tables, "gearbox": {
                "gear_ratios": list(overrides or ())[:MAX_GEARS]}})
            n = int(inputs.design.get("number_of_gears", 5))
            ov = parse_overrides(overrides, n)
            inputs, project = _run(inputs, tables, ov, full)
        notes = [str(w.message) for w in caught if issubclass(w.category, RangeWarning)]
        notes += [w for w in project.ratio_design.warnings if w not in notes]
        ev = Evaluation(tables, inputs, project, ov, tuple(notes))
        _CACHE[key] = ev
        while len(_CACHE) > CACHE_SIZE:
            _CACHE.popitem(last=False)
        return ev
    finally:
        _LOCK.release()


# -- formatting -----------------------------------------------------------------------
RATIO_COLUMNS = ("gear", "gearbox", "overall", "step", "v at ω_max [km/h]",
                 "top speed [km/h]", "grade in gear [°]")


def ratio_rows(project) -> list[dict]:
    """The ratio table, formatted as ``drivetrain design`` prints it (3 decimals)."""
    r = project.ratio_design
    rows = []
    for i in range(r.number_of_gears):
        step = f"{r.steps[i]:.3f}" if i < r.number_of_gears - 1 else ""
        rows.append(dict(zip(RATIO_COLUMNS, (
            str(i + 1), f"{r.gearbox_ratios[i]:.3f}", f"{r.overall_ratios[i]:.3f}", step,
            f"{r.speed_at_max_engine_speed[i] / KPH:.1f}",
            f"{r.top_speed_per_gear[i] / KPH:.1f}",
            f"{r.gradeability_torque[i] / DEG:.1f}"), strict=True)))
    return rows


def measures(project) -> list[tuple[str, str, float | None, int]]:
    """``(quantity, unit, value, decimals)`` of the performance table, display units.

    0–100 km/h, 80–120 km/h (kick-down, Example 4.3.9), 0–400 m and the speed
    there from the full-throttle run; top speed and gradeability from the
    ratio design (Eqs. 4.30–4.31).
    """
    r = project.ratio_design
    p = project.performance.results
    lo, hi = (v / KPH for v in p.passing_speeds)
    return [
        (f"0–{p.target_speed / KPH:.0f} km/h", "s", p.time_0_100, 2),
        (f"{lo:.0f}–{hi:.0f} km/h", "s", p.time_80_120, 2),
        (f"0–{p.target_distance:.0f} m", "s", p.time_400m, 2),
        (f"speed at {p.target_distance:.0f} m", "km/h", p.exit_speed_400m / KPH, 1),
        ("top speed", "km/h", r.top_speed / KPH, 1),
        ("maximum top speed (at maximum power)", "km/h", r.max_top_speed / KPH, 1),
        ("gradeability", "°", r.gradeability / DEG, 1),
        ("engine speed at top speed", "rpm", r.top_speed_engine_speed / RPM, 0),
    ]


def _fmt(x, digits):
    return "—" if x is None else f"{x:.{digits}f}"


def measure_rows(project, pinned=None) -> list[dict]:
    """The performance table: current value, pinned value and their difference."""
    now = measures(project)
    then = measures(pinned) if pinned is not None else [None] * len(now)
    rows = []
    for (q, unit, x, d), old in zip(now, then, strict=True):
        row = {"quantity": q, "unit": unit, "current": _fmt(x, d)}
        if pinned is not None:
            y = old[2]
            row["pinned"] = _fmt(y, d)
            row["difference"] = ("—" if x is None or y is None
                                 else f"{round(x, d) - round(y, d):+.{d}f}")
        rows.append(row)
    return rows


def summary_line(project) -> str:
    """One line as ``drivetrain design`` prints under its table."""
    r = project.ratio_design
    return (f"final drive {r.final_drive_ratio:.3f} | top speed in top gear "
            f"{r.top_speed / KPH:.1f} km/h | gradeability {r.gradeability / DEG:.1f}° "
            f"(adhesion {r.gradeability_friction / DEG:.1f}°, torque "
            f"{r.gradeability_torque[0] / DEG:.1f}°)")


#: The report's later sections the page shows as tabs: key -> tab title.
SECTIONS = {"tooth": "Tooth numbers (sec. 4.4)", "clutch": "Dry clutch (sec. 4.5.2)"}


def later_section(project, key: str) -> str | None:
    """HTML of one of the report's later sections (:data:`SECTIONS`), or None.

    The report's own section builders format it (tables and text, escaped);
    None if the project has not computed it (no clutch for a motor).
    """
    if key == "tooth" and project.tooth_numbers is not None:
        from drivetrain.report.gears import tooth_section

        return "".join(tooth_section(project.tooth_numbers).blocks)
    if key == "clutch" and project.clutch_sizing is not None:
        from drivetrain.report.clutch import clutch_section

        return "".join(clutch_section(project.clutch_sizing, figures=False).blocks)
    if key not in SECTIONS:
        raise KeyError(f"no later section {key!r}; known: {', '.join(SECTIONS)}")
    return None


def toml_text(ev: Evaluation) -> str:
    """The current inputs as a vehicle file (the writer of ``--save-inputs``).

    Ratios typed per gear are written as the ``[gearbox]`` table, which
    ``drivetrain simulate accel`` runs; ``drivetrain design`` designs from
    ``[design]`` again.
    """
    from drivetrain.io.vehicle import dumps_toml

    return dumps_toml(ev.inputs)


def report_html(ev: Evaluation) -> str:
    """The HTML report of ``drivetrain design`` for the current design."""
    from drivetrain.report.design import design_report

    with _LOCK:  # matplotlib figures: one report at a time
        return design_report(ev.project)
