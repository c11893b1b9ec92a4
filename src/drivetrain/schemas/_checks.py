"""Rules across the keys of an input file, checked where the file is read.

The per-key ranges live in :mod:`drivetrain.schemas._limits`; the rules here tie
keys together (a dead zone shorter than the stroke, a slope the tyres can
hold), reject keys that conflict or that the chosen option would silently
ignore, and estimate the size of a run before it starts. Every failure is an
:class:`~drivetrain.exceptions.InputFileError` of one line naming the file,
the key, the value as written (:func:`~drivetrain.schemas._source.as_written`)
and the rule, in the key's own units.
"""

from __future__ import annotations

import math

from drivetrain.exceptions import InputFileError
from drivetrain.schemas._limits import LIMITS, resource_limit
from drivetrain.schemas._source import as_written


def _bad(src, path, value, rule):
    """The error of key `path` with `value` (shown as the file wrote it)."""
    return InputFileError(f"{src}: {path} = {as_written(src, path, value)}: {rule}")


def _key(src, path, value) -> str:
    """``path = value`` with the value as the file wrote it."""
    return f"{path} = {as_written(src, path, value)}"


def _relation(src, path, value, rule, other, other_value, why=""):
    """The error of a rule between two keys, naming both with their values
    as written: ``cvt.min_ratio = 2.5 must be below cvt.max_ratio = 2.0``."""
    return InputFileError(f"{src}: {_key(src, path, value)} {rule} "
                          f"{_key(src, other, other_value)}{why}")


def check_order(src, low, low_value, high, high_value, why="", strict=True):
    """Raise unless the key `low` is below (or with `strict` False, at most) `high`.

    `low`/`high` are key paths, `why` an explanation appended to the rule.
    """
    if strict and not low_value < high_value:
        raise _relation(src, low, low_value, "must be below", high, high_value, why)
    if not strict and not low_value <= high_value:
        raise _relation(src, low, low_value, "must not exceed", high, high_value, why)


def _names(names, most=12, width=20) -> str:
    """A short list of names for a message (sorted, each and all truncated)."""
    items = sorted({str(n) for n in names})
    shown = [n if len(n) <= width else n[: width - 1] + "…" for n in items[:most]]
    more = f", … ({len(items) - most} more)" if len(items) > most else ""
    return "[" + ", ".join(repr(n) for n in shown) + more + "]"


def _given(model, name) -> bool:
    """Whether the file sets `name` to something else than its default.

    A key written with its default value changes nothing, so files written
    back by the package (which echo defaults) read again without complaint.
    """
    if name not in model.model_fields_set:
        return False
    return getattr(model, name) != type(model).model_fields[name].default


def _unused(src, table, model, names, why):
    """Raise for the first of `names` the file gives although `why` ignores it."""
    for name in names:
        if _given(model, name):
            raise _bad(src, f"{table}.{name}", getattr(model, name),
                       f"not used {why} (remove it)")


# -- vehicle files --------------------------------------------------------------------
#: Smallest aerodynamic coefficient c of a design (C_d·A 0.08 m², a faired bike). [kg/m]
MIN_DESIGN_AERO = 0.05
#: [vehicle] keys of the design file that a launch simulation does not use.
LAUNCH_UNUSED_VEHICLE_KEYS = (
    "front_weight_fraction", "cg_height_ratio", "cg_height_m", "wheelbase_m",
    "aero_height_ratio", "drive", "front_torque_share", "driveline_efficiency",
)

def check_vehicle(s, src, table="vehicle", launch=False):
    """[vehicle]: aerodynamic keys, CG height, AWD split (and launch use)."""
    aero = ("drag_coefficient", "frontal_area_m2", "air_density_kg_per_m3")
    if s.aerodynamic_coefficient_kg_per_m is not None:
        _unused(src, table, s, aero,
                "beside aerodynamic_coefficient_kg_per_m (give c, or C_d and A)")
    else:
        have = [k for k in ("drag_coefficient", "frontal_area_m2")
                if getattr(s, k) is not None]
        if len(have) == 1:
            other = ({"drag_coefficient", "frontal_area_m2"} - set(have)).pop()
            raise InputFileError(
                f"{src}: {table}.{other} is missing: {have[0]} needs it (or give "
                "aerodynamic_coefficient_kg_per_m)")
        if not have:
            raise InputFileError(
                f"{src}: {table}.aerodynamic_coefficient_kg_per_m is missing: give it, "
                "or drag_coefficient and frontal_area_m2")
    if not launch:
        from drivetrain.road_loads import aerodynamic_coefficient

        c = s.aerodynamic_coefficient_kg_per_m
        key = "aerodynamic_coefficient_kg_per_m"
        if c is None:
            c = float(aerodynamic_coefficient(s.drag_coefficient, s.frontal_area_m2,
                                              s.air_density_kg_per_m3))
            key = "frontal_area_m2"
        if c < MIN_DESIGN_AERO:
            raise _bad(src, f"{table}.{key}", getattr(s, key),
                       f"gives c = ½ρC_dA = {c:.3g} kg/m: a ratio design needs c >= "
                       f"{MIN_DESIGN_AERO:g} kg/m (the top speed is set by the drag)")
    if launch:
        _unused(src, table, s, LAUNCH_UNUSED_VEHICLE_KEYS, "by a launch simulation")
        return
    if s.drive != "awd":
        _unused(src, table, s, ("front_torque_share",),
                f"with {_key(src, f'{table}.drive', s.drive)}")
    if s.cg_height_m is not None and s.wheelbase_m:
        h_l = s.cg_height_m / s.wheelbase_m
        lim = LIMITS["vehicle.cg_height_ratio"]
        if not lim.contains(h_l):
            raise _bad(src, f"{table}.cg_height_m", s.cg_height_m,
                       f"with {_key(src, f'{table}.wheelbase_m', s.wheelbase_m)} it "
                       f"gives h/l = {h_l:.3g}, which {lim.rule()}")


#: Most coefficients of a torque polynomial (degree 7).
MAX_POLYNOMIAL_COEFFICIENTS = 8
#: Most points of a torque table.
MAX_TABLE_POINTS = 1000


def check_engine(s, src, table="engine"):
    """[engine]: the torque table and the speed range."""
    poly = s.torque_polynomial_rpm
    if poly is not None and not 1 <= len(poly) <= MAX_POLYNOMIAL_COEFFICIENTS:
        raise _bad(src, f"{table}.torque_polynomial_rpm", poly,
                   f"needs 1 to {MAX_POLYNOMIAL_COEFFICIENTS} coefficients, got "
                   f"{len(poly)}")
    if s.torque_table_speed_rpm is not None and \
            len(s.torque_table_speed_rpm) > MAX_TABLE_POINTS:
        raise _bad(src, f"{table}.torque_table_speed_rpm", s.torque_table_speed_rpm,
                   f"holds {len(s.torque_table_speed_rpm)} points, more than "
                   f"{MAX_TABLE_POINTS}")
    speeds, torques = s.torque_table_speed_rpm, s.torque_table_Nm
    if speeds is not None and torques is not None:
        if len(speeds) < 2:
            raise _bad(src, f"{table}.torque_table_speed_rpm", speeds,
                       "needs at least 2 points")
        if len(speeds) != len(torques):
            raise _bad(src, f"{table}.torque_table_Nm", torques,
                       f"needs one torque per speed of torque_table_speed_rpm "
                       f"({len(speeds)}), got {len(torques)}")
        speed_key = f"{table}.torque_table_speed_rpm"
        for i in range(1, len(speeds)):
            check_order(src, f"{speed_key}[{i - 1}]", speeds[i - 1],
                        f"{speed_key}[{i}]", speeds[i], " (the speeds strictly increase)")
        first = _key(src, f"{speed_key}[0]", speeds[0])
        last = _key(src, f"{speed_key}[{len(speeds) - 1}]", speeds[-1])
        for key in ("idle_speed_rpm", "max_speed_rpm"):
            x = getattr(s, key)
            if x is not None and not speeds[0] <= x <= speeds[-1]:
                raise _bad(src, f"{table}.{key}", x,
                           f"must lie within the torque table, {first} to {last} rpm")
    lo_key, lo = f"{table}.idle_speed_rpm", s.idle_speed_rpm
    if lo is None and speeds:
        lo_key, lo = f"{table}.torque_table_speed_rpm[0]", speeds[0]
    hi_key, hi = f"{table}.max_speed_rpm", s.max_speed_rpm
    if hi is None and speeds:
        hi_key, hi = f"{table}.torque_table_speed_rpm[{len(speeds) - 1}]", speeds[-1]
    if lo is not None and hi is not None:
        check_order(src, lo_key, lo, hi_key, hi,
                    " (the idle speed lies below the maximum speed)")


#: Smallest peak full-throttle torque of an engine or motor (a kart). [N·m]
MIN_PEAK_TORQUE = 1.0


def check_engine_curve(engine, s, src, table="engine"):
    """The built full-throttle curve: its peak between 1 and 50,000 N·m."""
    lim = LIMITS["engine.torque_table_Nm"]
    t_max = engine.max_torque
    if not (math.isfinite(t_max) and MIN_PEAK_TORQUE <= t_max <= lim.high):
        key = ("torque_polynomial_rpm" if s.torque_polynomial_rpm is not None
               else "torque_table_Nm")
        raise _bad(src, f"{table}.{key}", getattr(s, key),
                   f"the full-throttle torque peaks at {t_max:.4g} N·m: must be in "
                   f"[{MIN_PEAK_TORQUE:g}, {lim.high:g}] N·m (polynomial in rpm, "
                   "highest power first)")


#: Largest full-load power per kilogram of vehicle (a top-fuel dragster ~7,
#: a hypercar ~1). [W/kg]
MAX_SPECIFIC_POWER = 2000.0
#: Highest top speed a result may show (beyond any road tyre rating). [m/s]
MAX_TOP_SPEED = 500 / 3.6


def check_specific_power(vehicle, source, s, src):
    """The torque source's maximum power per kg of vehicle, at most 2 kW/kg."""
    p = float(source.max_power)
    if not p / vehicle.mass <= MAX_SPECIFIC_POWER:
        table = "engine" if getattr(source, "kind", "engine") == "engine" else "motor"
        key = ("max_torque_Nm" if table == "motor" else
               "torque_polynomial_rpm" if s.torque_polynomial_rpm is not None
               else "torque_table_Nm")
        raise _bad(src, f"{table}.{key}", getattr(s, key),
                   f"gives a maximum power of {p / 1e3:.4g} kW, "
                   f"{p / vehicle.mass / 1e3:.3g} kW per kg of vehicle: must be at most "
                   f"{MAX_SPECIFIC_POWER / 1e3:g} kW/kg")


#: Highest road speed in first gear at idle, and in top gear at the maximum
#: engine speed, of a plausible [gearbox] table. [km/h]
MAX_IDLE_SPEED_FIRST_GEAR = 50.0
MAX_SPEED_TOP_GEAR = 600.0


def check_gearing(vehicle, source, gearbox, src):
    """A [gearbox] table whose road speeds are those of a road vehicle."""
    n = gearbox.overall_ratios
    r = vehicle.wheel_radius
    v_idle = float(source.idle_speed) * r / n[0] * 3.6
    v_top = float(source.max_speed) * r / n[-1] * 3.6
    if v_idle > MAX_IDLE_SPEED_FIRST_GEAR:
        raise _bad(src, "gearbox.gear_ratios[0]", gearbox.gear_ratios[0],
                   f"with final_drive_ratio {gearbox.final_drive_ratio!r} the vehicle "
                   f"runs at {v_idle:.4g} km/h at idle in first gear: must be at most "
                   f"{MAX_IDLE_SPEED_FIRST_GEAR:g} km/h (a larger ratio)")
    if v_top > MAX_SPEED_TOP_GEAR:
        raise _bad(src, f"gearbox.gear_ratios[{len(n) - 1}]", gearbox.gear_ratios[-1],
                   f"with final_drive_ratio {gearbox.final_drive_ratio!r} the vehicle "
                   f"runs at {v_top:.4g} km/h at the maximum engine speed in top gear: "
                   f"must be at most {MAX_SPEED_TOP_GEAR:g} km/h (a larger ratio)")


def check_top_speed(top_speed, src):
    """A computed top speed [m/s] within what road tyres allow (500 km/h)."""
    from drivetrain.exceptions import InfeasibleDesignError

    if not top_speed <= MAX_TOP_SPEED:
        raise InfeasibleDesignError(
            f"{src}: the top speed comes out at {top_speed * 3.6:.4g} km/h, beyond "
            f"the {MAX_TOP_SPEED * 3.6:.0f} km/h of any road tyre: check the power, "
            "the drag and the gear ratios")


def check_motor(s, src, table="motor"):
    """[motor]: base speed within the speed range."""
    check_order(src, f"{table}.base_speed_rpm", s.base_speed_rpm,
                f"{table}.max_speed_rpm", s.max_speed_rpm, strict=False)


def check_road(s, src):
    """[road]: a slope the tyres can hold with the road's adhesion."""
    mu = s.adhesion_coefficient
    if s.grade_percent is not None:
        if abs(s.grade_percent) >= 100 * mu:
            raise _bad(src, "road.grade_percent", s.grade_percent,
                       f"|grade| must be below 100 × "
                       f"{_key(src, 'road.adhesion_coefficient', mu)} = {100 * mu:g} %: "
                       "no tyre holds the vehicle on a steeper road")
    elif s.slope_deg is not None:
        limit = math.degrees(math.atan(mu))
        if abs(s.slope_deg) >= limit:
            raise _bad(src, "road.slope_deg", s.slope_deg,
                       f"|slope| must be below atan("
                       f"{_key(src, 'road.adhesion_coefficient', mu)}) = {limit:.1f}°: "
                       "no tyre holds the vehicle on a steeper road")


def check_traction(vehicle, road, src):
    """μ·h/l < 1 for a driven rear axle (Eq. (4.25) has no solution beyond)."""
    mu, h_l = road.adhesion_coefficient, vehicle.cg_height_ratio
    if vehicle.drive in ("rwd", "awd") and h_l is not None and mu * h_l >= 1.0:
        raise _bad(src, "road.adhesion_coefficient", mu,
                   f"with h/l = {h_l:.3g} the product μ·h/l = {mu * h_l:.3g} must be "
                   "below 1 (the front wheels would lift before the rear tyres slip, "
                   "Eq. 4.25)")


_SPACING_KEYS = {
    "progression_factor": "progressive",
    "two_level_speed_ratio": "two_level",
    "locus_slope": "linear_locus",
    "relative_low_speeds": "shift_speeds",
}
_TOP_GEAR_KEYS = {
    "target_top_speed_kph": "target_speed",
    "top_engine_speed_factor": "engine_speed",
    "top_gear_method": "target_speed",
}


def check_design(s, src):
    """[design]: options that the chosen spacing or top-gear rule would ignore."""
    for key, spacing in _SPACING_KEYS.items():
        if _given(s, key) and s.spacing != spacing:
            raise _bad(src, f"design.{key}", getattr(s, key),
                       f"only used with spacing = {spacing!r}, not "
                       f"{_key(src, 'design.spacing', s.spacing)} (remove it)")
    for key, rule in _TOP_GEAR_KEYS.items():
        if _given(s, key) and s.top_gear != rule:
            raise _bad(src, f"design.{key}", getattr(s, key),
                       f"only used with top_gear = {rule!r}, not "
                       f"{_key(src, 'design.top_gear', s.top_gear)} (remove it)")
    if _given(s, "top_gearbox_ratio") and s.final_drive_ratio is not None:
        raise _bad(src, "design.top_gearbox_ratio", s.top_gearbox_ratio,
                   "only used when final_drive_ratio is omitted, but "
                   f"{_key(src, 'design.final_drive_ratio', s.final_drive_ratio)} "
                   "(remove one)")
    if s.relative_low_speeds is not None and s.spacing == "shift_speeds" \
            and len(s.relative_low_speeds) != s.number_of_gears - 1:
        raise _bad(src, "design.relative_low_speeds", s.relative_low_speeds,
                   f"needs {_key(src, 'design.number_of_gears', s.number_of_gears)}"
                   f" - 1 = {s.number_of_gears - 1} values, got "
                   f"{len(s.relative_low_speeds)}")


def relevant_design_options(options: dict) -> dict:
    """The design options without those the chosen rules ignore (for writing)."""
    d = dict(options)
    for key, spacing in _SPACING_KEYS.items():
        if d.get("spacing") != spacing:
            d.pop(key, None)
    for key, rule in _TOP_GEAR_KEYS.items():
        if d.get("top_gear") != rule:
            d.pop(key, None)
            if key == "target_top_speed_kph":
                d.pop("target_top_speed", None)
    if d.get("final_drive_ratio") is not None:
        d.pop("top_gearbox_ratio", None)
    return d


def check_gearbox(s, src):
    """[gearbox]: one inertia and efficiency per gear, decreasing ratios."""
    n = len(s.gear_ratios)
    for key in ("gear_inertias_kg_m2", "efficiencies"):
        v = getattr(s, key)
        if v is not None and len(v) != n:
            raise _bad(src, f"gearbox.{key}", v, f"needs one value per gear ({n})")
    for i in range(1, n):
        check_order(src, f"gearbox.gear_ratios[{i}]", s.gear_ratios[i],
                    f"gearbox.gear_ratios[{i - 1}]", s.gear_ratios[i - 1],
                    " (the gear before it)")


def check_design_file(s, src):
    """Every cross-key rule of a vehicle design file (schema `s`)."""
    check_vehicle(s.vehicle, src)
    if s.engine is not None:
        check_engine(s.engine, src)
    if s.motor is not None:
        check_motor(s.motor, src)
    check_road(s.road, src)
    check_design(s.design, src)
    if s.gearbox is not None:
        check_gearbox(s.gearbox, src)


# -- launch files ---------------------------------------------------------------------
#: Output step of the launch simulation (ClutchEngagementStudy.sample_step). [s]
LAUNCH_SAMPLE_STEP = 2e-3

_THROTTLE_KEYS = {  # key → scenarios that use it
    "throttle_percent": ("sudden", "constant", "exponential"),
    "initial_throttle_percent": ("exponential",),
    "throttle_rate_per_s": ("exponential",),
    "throttle_lead_time_s": ("constant",),
    "part_throttle_model": ("sudden", "constant", "exponential"),
    "progression_speed_rad_per_s": ("sudden", "constant", "exponential"),
}


#: the clutch-file tables a pedal release reads
CLUTCH_TABLES = ("plate", "spring", "actuation", "cushion")


def _check_launch_tables(s, src):
    """Rules across tables: one source, a throttle needs an engine, clutch tables."""
    def fail(msg):
        raise InputFileError(f"{src}: {msg}")

    if (s.engine is None) == (s.constant_torque is None):
        fail("give exactly one torque source: an [engine] or a [constant_torque] table")
    if s.engine is None and s.launch.throttle_scenario != "none":
        fail(f"launch.throttle_scenario = {s.launch.throttle_scenario!r}: needs an "
             "[engine] table (full-throttle curve); a constant torque has no throttle")
    r = s.release
    given = [t for t in CLUTCH_TABLES if getattr(s, t) is not None]
    if r.kind == "uniform":
        if r.max_torque_Nm is None:
            fail("release.max_torque_Nm is missing (required for a uniform release: "
                 "the clutch capacity)")
        if given:
            fail(f"the clutch tables {', '.join(f'[{t}]' for t in given)} belong to a "
                 "pedal release (release.kind = 'pedal'); a uniform release takes "
                 "release.max_torque_Nm")
        return
    missing = [f"[{t}]" for t in CLUTCH_TABLES if t not in given]
    if missing:
        fail(f"release.kind = 'pedal' needs the clutch tables {', '.join(missing)} "
             "(as in the clutch file)")
    for key, why in (
        ("torque_limit", "max_torque_Nm is the pedal release's torque limit (omit it "
         "for none)"),
        ("static_capacity_ratio", "a pedal release takes µs/µk from "
         "plate.static_friction_coefficient"),
    ):
        if getattr(r, key) is not None:
            fail(f"release.{key} = {getattr(r, key)!r}: does not apply to a pedal "
                 f"release: {why}")


def check_launch_file(s, src):
    """Every cross-key rule of a launch file, and its simulation size.

    The tables shared with the other file kinds ([vehicle], [engine],
    [gearbox], the clutch tables) are checked by their own rules; here the
    launch's: the throttle keys its scenario uses, a constant torque the
    clutch can hold, the stall speed below the start speed, and the number of
    output steps of the run.
    """
    _check_launch_tables(s, src)
    check_vehicle(s.vehicle, src, launch=True)
    if s.engine is not None:
        check_engine(s.engine, src)
    if s.gearbox is not None:
        check_gearbox(s.gearbox, src)
    la, rel = s.launch, s.release
    for key, scenarios in _THROTTLE_KEYS.items():
        if _given(la, key) and la.throttle_scenario not in scenarios:
            raise _bad(src, f"launch.{key}", getattr(la, key),
                       "not used with "
                       f"{_key(src, 'launch.throttle_scenario', la.throttle_scenario)} "
                       "(remove it)")
    if _given(la, "progression_speed_rad_per_s") and la.part_throttle_model != \
            "progressive":
        raise _bad(src, "launch.progression_speed_rad_per_s",
                   la.progression_speed_rad_per_s,
                   "only used with part_throttle_model = 'progressive' (remove it)")
    torque = None if s.constant_torque is None else s.constant_torque.torque_Nm
    if torque is not None and rel.max_torque_Nm is not None:
        cap = rel.max_torque_Nm * (rel.static_capacity_ratio or 1.0)
        if torque >= cap:
            factor = ("" if rel.static_capacity_ratio is None else " × " + _key(
                src, "release.static_capacity_ratio", rel.static_capacity_ratio))
            raise _bad(src, "constant_torque.torque_Nm", torque,
                       "must be below the clutch capacity, "
                       f"{_key(src, 'release.max_torque_Nm', rel.max_torque_Nm)}"
                       f"{factor} = {cap:g} N·m: a constant torque above it races the "
                       "engine without bound")
    check_order(src, "launch.stall_speed_rpm", la.stall_speed_rpm,
                "launch.initial_engine_speed_rpm", la.initial_engine_speed_rpm)
    if la.end_time_s is not None:
        t_end, key = la.end_time_s, "launch.end_time_s"
    else:
        t_end, key = rel.release_time_s + 1.0, "release.release_time_s"
    steps = t_end / LAUNCH_SAMPLE_STEP
    limit = resource_limit("launch_steps")
    if steps > limit:
        value = la.end_time_s if la.end_time_s is not None else rel.release_time_s
        raise _bad(src, key, value,
                   f"a {t_end:g} s run takes {steps:.3g} steps of "
                   f"{LAUNCH_SAMPLE_STEP * 1e3:g} ms, above the limit {limit:.3g} "
                   f"({limit * LAUNCH_SAMPLE_STEP:g} s; raise it with drivetrain "
                   "--resource-factor)")


#: Plate temperature rise above which a launch result carries a warning. [K]
LINING_TEMPERATURE_RISE = 300.0


def check_launch_result(result, src):
    """Plausibility of a simulated launch: no runaway engine, a hot lining warned.

    Raises InfeasibleDesignError when the engine speed leaves the range any
    engine reaches (the clutch cannot hold the engine torque, so a constant
    or full-throttle torque with no governor races it); warns (RangeWarning)
    when the lumped plate temperature rise exceeds what a dry lining survives.
    """
    import warnings

    import numpy as np

    from drivetrain.exceptions import InfeasibleDesignError, RangeWarning
    from drivetrain.units import RPM

    top = LIMITS["engine.max_speed_rpm"].high
    w = np.asarray(result.engine_speed, dtype=float)
    if w.size and not (np.all(np.isfinite(w)) and np.max(np.abs(w)) / RPM <= top):
        i = int(np.argmax(~np.isfinite(w) | (np.abs(w) / RPM > top)))
        t = float(np.asarray(result.time)[i])
        raise InfeasibleDesignError(
            f"{src}: the engine speed passes {top:g} rpm at t = {t:.3g} s: the engine "
            "torque has no speed limit here (a constant_torque.torque_Nm, or a "
            "clutch that cannot hold it); shorten launch.end_time_s or raise "
            "release.max_torque_Nm")
    dt = result.temperature_rise
    if dt is not None and not dt <= LINING_TEMPERATURE_RISE:
        warnings.warn(
            f"{src}: the plate temperature rises by {dt:.4g} K (lumped, Eq. 4.189 "
            f"loss over launch.thermal_mass_J_per_K), above the "
            f"{LINING_TEMPERATURE_RISE:g} K a dry lining survives",
            RangeWarning, stacklevel=2)


# -- clutch files ---------------------------------------------------------------------
def check_clutch_file(s, src):
    """Every cross-key rule of a clutch file (before the components are built)."""
    p, sp, a = s.plate, s.spring, s.actuation
    check_order(src, "plate.inner_radius_mm", p.inner_radius_mm,
                "plate.outer_radius_mm", p.outer_radius_mm)
    if p.static_friction_coefficient is not None:
        check_order(src, "plate.friction_coefficient", p.friction_coefficient,
                    "plate.static_friction_coefficient", p.static_friction_coefficient,
                    " (static friction is at least the kinetic)", strict=False)
    if not sp.inner_diameter_mm < sp.belleville_inner_diameter_mm < \
            sp.outer_diameter_mm:
        raise _bad(src, "spring.belleville_inner_diameter_mm",
                   sp.belleville_inner_diameter_mm,
                   f"must lie between "
                   f"{_key(src, 'spring.inner_diameter_mm', sp.inner_diameter_mm)} and "
                   f"{_key(src, 'spring.outer_diameter_mm', sp.outer_diameter_mm)}")
    check_order(src, "spring.wear_in_travel_mm", sp.wear_in_travel_mm,
                "spring.set_deflection_mm", sp.set_deflection_mm)
    check_order(src, "actuation.dead_zone_mm", a.dead_zone_mm,
                "actuation.max_pedal_travel_mm", a.max_pedal_travel_mm)
    from drivetrain.clutch_linkage import linkage_ratio

    stroke_mm = a.max_pedal_travel_mm / float(linkage_ratio(
        a.pedal_lever_ratio, a.release_lever_ratio, a.hydraulic_ratio))
    if not a.dead_zone_mm < stroke_mm:
        raise _bad(src, "actuation.dead_zone_mm", a.dead_zone_mm,
                   f"must be below the bearing travel at full pedal, {stroke_mm:.4g} mm "
                   "(max_pedal_travel_mm over the linkage ratio)")


def check_clutch_system(system, s, src):
    """Rules on the built clutch in the file's units (the lining pressure)."""
    p_max = s.plate.max_pressure_kPa
    if p_max is not None:
        peak = float(system.plate.peak_pressure(system.spring.set_load)) / 1e3
        if peak > p_max * (1 + 1e-9):
            raise _bad(src, "plate.max_pressure_kPa", p_max,
                       f"the spring's set load gives a peak lining pressure of "
                       f"{peak:.0f} kPa (uniform wear), above this limit")


# -- box and train files --------------------------------------------------------------
def check_box(b, src):
    """[box]: tooth range, centre-distance window, modules and search size."""
    if b.modules_mm is not None and len(b.modules_mm) == 0:
        raise _bad(src, "box.modules_mm", b.modules_mm,
                   "must hold at least one module (omit the key for the default "
                   "1–6 mm series)")
    check_order(src, "box.min_teeth", b.min_teeth, "box.max_teeth", b.max_teeth,
                strict=False)
    if b.max_centre_distance_mm is not None:
        check_order(src, "box.min_centre_distance_mm", b.min_centre_distance_mm,
                    "box.max_centre_distance_mm", b.max_centre_distance_mm, strict=False)


def check_train(t, src):
    """[train]: unique names, and every reference names a member or element."""
    for table, items, attr in (("sets", t.sets, "name"), ("elements", t.elements, "name"),
                               ("gears", t.gears, "gear")):
        seen = set()
        for i, item in enumerate(items):
            name = getattr(item, attr)
            if name in seen:
                raise _bad(src, f"train.{table}[{i}].{attr}", name,
                           f"is used twice; {table} need distinct names")
            seen.add(name)
    members = set()
    for st in t.sets:
        members |= {st.sun, st.ring, st.carrier}
    ends = members | {t.input_member, t.output_member}
    for i, grp in enumerate(t.shafts):
        if len(set(grp)) != len(grp):
            raise _bad(src, f"train.shafts[{i}]", grp, "names a member twice")
        for j, name in enumerate(grp):
            if name not in ends:
                raise _bad(src, f"train.shafts[{i}][{j}]", name,
                           f"is not a set member, input_member ({t.input_member!r}) "
                           f"or output_member ({t.output_member!r}); set members: "
                           f"{_names(members)}")
    connected = set(members)
    for grp in t.shafts:
        connected |= set(grp)
    for e in t.elements:
        connected |= set(e.members)
    for key in ("input_member", "output_member"):
        name = getattr(t, key)
        if name not in connected:
            raise _bad(src, f"train.{key}", name,
                       f"is not joined to the train; members: {_names(members)}")
    members = ends
    if len(set(t.fixed)) != len(t.fixed):
        raise _bad(src, "train.fixed", t.fixed, "names a member twice")
    for i, name in enumerate(t.fixed):
        if name not in members:
            raise _bad(src, f"train.fixed[{i}]", name,
                       f"is not a member; members: {_names(members)}")
    for i, e in enumerate(t.elements):
        need = {"clutch": 2, "brake": 1}[e.kind]
        if len(e.members) != need or len(set(e.members)) != need:
            raise _bad(src, f"train.elements[{i}].members", e.members,
                       f"a {e.kind} needs {need} distinct member(s)")
        for j, name in enumerate(e.members):
            if name not in members:
                raise _bad(src, f"train.elements[{i}].members[{j}]", name,
                           f"is not a member; members: {_names(members)}")
    labels = [e.name for e in t.elements]
    for i, g in enumerate(t.gears):
        if not g.engaged:
            raise _bad(src, f"train.gears[{i}].engaged", g.engaged,
                       "must name at least one shift element")
        for j, name in enumerate(g.engaged):
            if name not in labels:
                raise _bad(src, f"train.gears[{i}].engaged[{j}]", name,
                           f"is not a shift element; elements: {_names(labels)}")
        if len(set(g.engaged)) != len(g.engaged):
            raise _bad(src, f"train.gears[{i}].engaged", g.engaged,
                       "names an element twice")


# -- schedule files -------------------------------------------------------------------
def check_schedule_lines(s, src):
    """[schedule]: the relations of the shift and lock-up lines, naming both keys.

    The rules of :func:`drivetrain.shifting.schedule.check_schedule` that tie
    two entries together (throttle points increasing from 0 to 1, each line
    non-decreasing in throttle, each downshift line below its upshift line,
    the lines increasing from gear to gear, unlock below lock), checked on the
    same speeds the schedule is built from (km/h × KPH, so exactly what the
    component accepts is accepted) and reported with both entries as written.
    Call it after the line lengths are checked.
    """
    from drivetrain.shifting.schedule import _HYSTERESIS_MIN
    from drivetrain.units import KPH

    x = s.throttle
    t = "schedule.throttle"
    if x[0] != 0.0:
        raise _bad(src, f"{t}[0]", x[0], "must be 0 (the throttle points run from 0 "
                   "to 1)")
    for j in range(1, len(x)):
        check_order(src, f"{t}[{j - 1}]", x[j - 1], f"{t}[{j}]", x[j],
                    " (the throttle points increase strictly from 0 to 1)")
    if x[-1] != 1.0:
        raise _bad(src, f"{t}[{len(x) - 1}]", x[-1], "must be 1 (the throttle points "
                   "run from 0 to 1)")

    def at(j):
        return f" at {_key(src, f'{t}[{j}]', x[j])}"

    lines = {key: [[v * KPH for v in getattr(p, key)] for p in s.pairs]
             for key in ("upshift_kph", "downshift_kph")}
    if not all(math.isfinite(v) and v > 0 for ln in lines.values() for line in ln
               for v in line):
        return  # the component names a speed that is not finite and > 0
    for key in ("upshift_kph", "downshift_kph"):
        for i, p in enumerate(s.pairs):
            v, raw = lines[key][i], getattr(p, key)
            for j in range(1, len(x)):
                if v[j] - v[j - 1] < 0:
                    raise _relation(src, f"schedule.pairs[{i}].{key}[{j}]", raw[j],
                                    "must not be below",
                                    f"schedule.pairs[{i}].{key}[{j - 1}]", raw[j - 1],
                                    " (a shift line must not decrease with throttle)")
    for i, p in enumerate(s.pairs):
        up, dn = lines["upshift_kph"][i], lines["downshift_kph"][i]
        for j in range(len(x)):
            if dn[j] >= up[j] * (1 - _HYSTERESIS_MIN):
                raise _relation(src, f"schedule.pairs[{i}].downshift_kph[{j}]",
                                p.downshift_kph[j], "must be below",
                                f"schedule.pairs[{i}].upshift_kph[{j}]", p.upshift_kph[j],
                                f"{at(j)} (hysteresis: the downshift line is left of "
                                "the upshift line)")
    for key in ("upshift_kph", "downshift_kph"):
        for i in range(1, len(s.pairs)):
            for j in range(len(x)):
                if lines[key][i][j] - lines[key][i - 1][j] <= 0:
                    raise _relation(src, f"schedule.pairs[{i - 1}].{key}[{j}]",
                                    getattr(s.pairs[i - 1], key)[j], "must be below",
                                    f"schedule.pairs[{i}].{key}[{j}]",
                                    getattr(s.pairs[i], key)[j],
                                    f"{at(j)} (the lines increase from gear to gear, "
                                    "otherwise a gear is skipped unintentionally)")
    for m, lu in sorted(enumerate(s.lockup), key=lambda e: e[1].gear):
        lock = [v * KPH for v in lu.lock_kph]
        unlock = [v * KPH for v in lu.unlock_kph]
        if not (all(math.isfinite(v) for v in lock + unlock) and min(lock) > 0):
            return  # the component names a non-finite or non-positive lock-up line
        for j in range(len(x)):
            if unlock[j] >= lock[j]:
                raise _relation(src, f"schedule.lockup[{m}].unlock_kph[{j}]",
                                lu.unlock_kph[j], "must be below",
                                f"schedule.lockup[{m}].lock_kph[{j}]", lu.lock_kph[j],
                                f"{at(j)} (hysteresis)")
        for j in range(1, len(x)):
            if lock[j] - lock[j - 1] < 0:
                raise _relation(src, f"schedule.lockup[{m}].lock_kph[{j}]", lu.lock_kph[j],
                                "must not be below", f"schedule.lockup[{m}].lock_kph[{j - 1}]",
                                lu.lock_kph[j - 1], " (a lock-up line must not fall with "
                                "throttle)")
