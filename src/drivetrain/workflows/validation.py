r"""Validation against real cars: predicted vs published 0–100 km/h and top speed.

:class:`FleetValidation` runs the full-throttle model of section 4.3.4 for every
car of a fleet table (:func:`drivetrain.schemas.fleet.parse_fleet`) in **one**
call of the batch engine :func:`drivetrain.performance.acceleration_performance`
and scores it against the published figures.

One call for all cars
---------------------
The batch engine takes per-design arrays (ratios, masses, drag, radius,
efficiency, inertias, idle/max/launch speeds, shift time, torque scale) but one
torque curve. The cars' curves differ in level and speed; they share the
normalized shape :data:`FULL_LOAD_SHAPE`, :math:`T/T_P = f(\omega/\omega_P)`
with :math:`T_P = P_{max}/\omega_P`. Car *i*'s curve :math:`T_i(\omega) =
T_{P,i} f(\omega/\omega_{P,i})` is carried exactly by the one curve
:math:`T'(\omega') = f(\omega'/\omega_{ref})` if its engine speeds are scaled
by :math:`k_i = \omega_{ref}/\omega_{P,i}` (overall ratios :math:`k_i n`, idle,
limit and launch speeds :math:`k_i\omega`, engine and gearbox inertias
:math:`I/k_i^2` so that :math:`I n^2` is unchanged) and its torque by
``torque_scale`` :math:`s_i = P_{max,i}/\omega_{ref}` (:math:`s_i n' = T_{P,i} n`):
wheel force, engine power and inertia forces are those of the car. So every
car, and every uncertainty variant, is one row of one call.

The shape
---------
:data:`FULL_LOAD_SHAPE` is a generic turbocharged full-load curve written for
this table, a PCHIP through points of :math:`T/T_P`: 0.75 at :math:`0.15\,
\omega_P`, a plateau of 1.2 from 0.4 to 0.72 (the table's median of
:math:`T_{max}/T_P` is 1.19 at a median :math:`\omega_T/\omega_P` of 0.44),
then falling so that the power rises to 1 at :math:`\omega_P` and falls to 0.9
at :math:`1.2\,\omega_P`. For the 0–100 km/h run it is scaled so that both
the car's :math:`P_{max}` and :math:`T_{max}` are met (rule
``FleetRules.acceleration_anchor = 'both_peaks'``: its power peak speed then
moves by :math:`\tau_{shape}/\tau_i`; a full-throttle launch and the low gears
run on the torque plateau); for the top speed, reached near the power peak,
it is scaled through the power peak (:math:`P_{max}` at :math:`\omega_P`).
The curve-shape variant of the error bar takes the other anchor.

Road load and grip
------------------
The rolling resistance rises with speed, :math:`f_R(v) = f_0 + f_2
(v/100\,\mathrm{km/h})^2` (``FleetRules.rolling_resistance``): the batch
engine's road load :math:`m g f_R + c v^2` (Eq. (4.28)) carries it exactly
with the constant :math:`f_0` and :math:`c = \tfrac12\rho C_d A + f_2 m g
/ (100\,\mathrm{km/h})^2`. The adhesion limit of the driven axle(s) with
the load transfer under acceleration (CG height, Eqs. (4.19)–(4.20); RWD
gains load, FWD loses it) is the batch engine's; the peak adhesion
coefficient is a rule of the car's power-to-weight
(``FleetRules.adhesion_coefficients``: performance tyres, :math:`\mu_p` =
1.15, from 150 W/kg; touring tyres 1.0 below).

Drag and the scored top speeds
------------------------------
The drag coefficient is the body type's, raised by 1 % a year for a model
released before 2010 (``FleetRules.drag_coefficient``). Published top speeds
at an electronic limit (250 km/h, or marked) are not scored, nor — a rule of
the data, not physics — those that are a multiple of 5 km/h and that the
predicted power-limited top speed exceeds by more than 10 %
(``FleetRules.unmarked_limits``; rows flagged ``top_speed_unmarked_limit``
and listed in the notes).

Uncertainty
-----------
Each car's 0–100 km/h time is rerun with C_d ±10 %, with the curve-shape
variant and with the shift time ×0.5 and ×1.5; the error bar is the
root-sum-square of each factor's largest change.

Automatics
----------
Each automatic is classified by the rule of
:func:`~drivetrain.schemas.fleet.classify_automatic`. Converter automatics
launch through the quasi-static converter launch
(:func:`drivetrain.performance.converter_launch.converter_launch`) of a
generic converter (:func:`generic_converter`, K scaled so that the stall
speed lands at ``FleetRules.converter_stall_speed_rpm``, 2300 rpm, the
middle of the typical 2000–2600 rpm), given to the batch engine as its
``launch=``, and upshift
under power (shift time 0; with at most ``FleetRules.converter_open_max_gears``
gears the converter stays open, in its coupling range, through the
``converter_open_gears`` lowest gears: ``FleetRules.gear_efficiency_factors``);
DCTs run as a manual with a clutch launch and the DCT's short equivalent
shift time; CVTs (none in the bundled table) run
with the stepped stand-in and are flagged ``stand_in``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from drivetrain._results import Result
from drivetrain.constants import STANDARD_GRAVITY
from drivetrain.converter import absorption_at
from drivetrain.engine import table_torque_curve
from drivetrain.exceptions import ParameterError
from drivetrain.performance import (
    LaunchResult,
    acceleration_performance,
    slipping_clutch_launch,
    top_speeds_per_gear,
)
from drivetrain.performance.converter_launch import converter_launch
from drivetrain.schemas.fleet import FleetRules, FleetTable
from drivetrain.units import KPH, RPM

__all__ = [
    "FULL_LOAD_SHAPE",
    "NA_FULL_LOAD_SHAPE",
    "FleetValidation",
    "ValidationResult",
    "combined_curve",
    "fleet_arrays",
    "power_law_fit",
    "score",
]

#: normalized full-load shape: (ω/ω_P, T/T_P) points (PCHIP between them)
FULL_LOAD_SHAPE = (
    (0.12, 0.15, 0.25, 0.40, 0.72, 0.85, 1.00, 1.10, 1.20, 1.30),
    (0.70, 0.75, 0.98, 1.20, 1.20, 1.125, 1.00, 0.88, 0.75, 0.62),
)

#: normalized full-load shape of a naturally aspirated engine: (ω/ω_P, T/T_P)
#: points (PCHIP between them); see "The shapes" above
NA_FULL_LOAD_SHAPE = (
    (0.12, 0.15, 0.25, 0.40, 0.55, 0.65, 0.75, 0.85, 1.00, 1.10, 1.20, 1.30),
    (0.80, 0.84, 0.94, 1.06, 1.13, 1.15, 1.14, 1.115, 1.00, 0.87, 0.76, 0.64),
)

#: reference speed of the normalized curve (the shape's power peak) [rad/s]
REFERENCE_SPEED = 500.0
#: reference speed of the naturally aspirated shape in the one curve of the
#: batch call: its speed range [0.12, 1.3] × 20000 rad/s lies far above the
#: turbocharged shape's [0.12, 1.3] × 500 rad/s, so one curve carries both
#: (each shape's end values held to the middle of the gap: 3.05 × 500 rad/s,
#: 0.076 × 20000 rad/s)
NA_REFERENCE_SPEED = 20000.0

#: uncertainty variants: name → (Cd factor, shift-time factor, other anchor);
#: "other anchor": the shape scaled by the anchor that
#: ``FleetRules.acceleration_anchor`` does not name
VARIANTS = {
    "base": (1.0, 1.0, False),
    "cd_plus_10": (1.1, 1.0, False),
    "cd_minus_10": (0.9, 1.0, False),
    "curve_shape": (1.0, 1.0, True),
    "shift_time_x1.5": (1.0, 1.5, False),
    "shift_time_x0.5": (1.0, 0.5, False),
}
#: the variant run through the power peak whatever the rule (the top speed)
POWER_PEAK_VARIANT = "curve_shape"
#: factor → variants whose largest change is that factor's share of the bar
FACTORS = {"drag": ("cd_plus_10", "cd_minus_10"), "curve_shape": ("curve_shape",),
           "shift_time": ("shift_time_x1.5", "shift_time_x0.5")}


_CONVERTERS: dict = {}


def generic_converter(rules: FleetRules):
    """The library converter of every converter automatic, before scaling.

    Parameters
    ----------
    rules : FleetRules
        Its ``converter`` names the library entry. [-]

    Returns
    -------
    TorqueConverter
        Read once per process. [-]
    """
    from drivetrain.library import converter

    if rules.converter not in _CONVERTERS:
        _CONVERTERS[rules.converter] = converter(rules.converter)
    return _CONVERTERS[rules.converter]


def normalized_curve(shape=FULL_LOAD_SHAPE, reference_speed=REFERENCE_SPEED):
    """The shape as a :class:`~drivetrain.engine.PiecewiseCubic` of speed [rad/s].

    Returns
    -------
    PiecewiseCubic
        :math:`f(\\omega/\\omega_{ref})`, 1 at the reference speed. [N·m]
    """
    x, y = (np.asarray(a, dtype=float) for a in shape)
    return table_torque_curve(x * reference_speed, y)


def combined_curve(shapes=((FULL_LOAD_SHAPE, REFERENCE_SPEED),
                            (NA_FULL_LOAD_SHAPE, NA_REFERENCE_SPEED))):
    r"""One curve carrying several normalized shapes at separate speed ranges.

    The pieces of each shape's curve (:func:`normalized_curve`) are kept as
    they are, joined by a straight piece across the gap between the ranges,
    so that on each shape's range the curve is exactly that shape: a row
    whose speeds are scaled to :math:`\omega_{ref}` of its shape runs on it
    (the batch engine takes one curve and per-row speed scales).

    Parameters
    ----------
    shapes : sequence of (shape, reference speed)
        In increasing speed, the ranges not overlapping. [-, rad/s]

    Returns
    -------
    PiecewiseCubic
        The joined curve. [N·m]

    Examples
    --------
    >>> c = combined_curve()
    >>> round(float(c(500.0)), 12), round(float(c(20000.0)), 12)
    (1.0, 1.0)
    """
    from drivetrain.engine import PiecewiseCubic

    breaks, coef, prev = [], [], None
    for shape, w_ref in shapes:
        cur = normalized_curve(shape, w_ref)
        x, c = np.asarray(cur.breaks), np.asarray(cur.coefficients)
        if prev is not None:
            x0, y0 = breaks[-1], float(prev(breaks[-1]))
            if x[0] <= x0:
                raise ParameterError(
                    f"shape ranges overlap at {x[0]:g} rad/s", field="shapes",
                    value=w_ref, rule="ranges in increasing speed, not overlapping")
            # across the gap each shape's end value is held (as outside a
            # curve's knots) up to the middle of the gap
            mid = 0.5 * (x0 + x[0])
            coef.append(np.array([[0.0, 0.0], [0.0, 0.0], [0.0, 0.0],
                                  [y0, float(cur(x[0]))]]))
            breaks = [*breaks, mid]
        breaks = [*breaks, *x]
        coef.append(c)
        prev = cur
    return PiecewiseCubic(np.array(breaks), np.concatenate(coef, axis=1))


def _shape_peak(curve, lo, hi):
    w = np.linspace(lo, hi, 4001)
    return float(np.max(curve(w)))


def fleet_arrays(cars, rules: FleetRules, variants=VARIANTS, curve=None):
    """Batch-engine arguments of every car × variant (rows: variant-major).

    Parameters
    ----------
    cars : sequence of FleetCar
        The cars.
    rules : FleetRules
        Estimation rules.
    variants : dict, default VARIANTS
        name → (C_d factor, shift-time factor, other anchor than
        ``rules.acceleration_anchor``). [-]
    curve : PiecewiseCubic, optional
        The normalized curve (default :func:`normalized_curve`).

    Returns
    -------
    dict
        Keyword arguments of :func:`~drivetrain.performance.acceleration_performance`
        plus ``drives``, ``real_gears`` (gears per row), ``k`` (speed scale
        per row) and ``converter`` (per row: ``kinds``, the normalized
        ``stall_speed`` of the converter rule, the ``turbine_inertia`` and the
        ``launch_efficiency``: the launch's driveline efficiency, without the
        open-converter factor); ``driveline_efficiency`` is per gear,
        (rows, gears), with that factor (``FleetRules.gear_efficiency_factors``).
    """
    curve = curve or combined_curve()
    # the shape of each car (FleetRules.full_load_shape_by_aspiration): its
    # reference speed in the one curve and the shape's T_max / T_P
    na = np.array([rules.full_load_shape_by_aspiration and not car.turbo
                   for car in cars])
    w_ref = np.where(na, NA_REFERENCE_SPEED, REFERENCE_SPEED)
    tau_shape = np.where(
        na, _shape_peak(curve, 0.12 * NA_REFERENCE_SPEED, 1.3 * NA_REFERENCE_SPEED),
        _shape_peak(curve, 0.12 * REFERENCE_SPEED, 1.3 * REFERENCE_SPEED))
    nc, nv = len(cars), len(variants)
    g = max(c.gear_count for c in cars)
    conv = generic_converter(rules)
    conv_inertia = conv.pump_inertia + conv.turbine_inertia
    c = {k: np.empty(nc) for k in (
        "P", "wP", "T", "m", "r", "cda", "eta", "ie", "iw", "hl", "bl",
        "st", "ratio_max", "launch", "mu")}
    n = np.empty((nc, g))
    gear_eta = np.ones((nc, g))     # the open-converter rule, per gear
    real = np.empty(nc, dtype=int)
    drive = []
    for i, car in enumerate(cars):
        ng = car.gear_count
        real[i] = ng
        # gears beyond a car's last one (the array is rectangular): ratios far
        # below its top gear; the run reaches 100 km/h well before
        n[i, :ng] = car.overall_ratios
        n[i, ng:] = car.overall_ratios[-1] * 0.5 ** np.arange(1, g - ng + 1)
        c["P"][i], c["wP"][i], c["T"][i] = (car.max_power, car.max_power_speed,
                                            car.max_torque)
        c["m"][i], c["r"][i] = car.test_mass, car.wheel_radius
        cd = rules.drag_coefficient(car.body, car.release_year)
        c["cda"][i] = cd * rules.area_fill * car.frontal_area
        eta = rules.driveline_efficiencies[car.drive]
        if car.automatic_type is not None:
            eta *= rules.automatic_efficiency[car.automatic_type]
        c["eta"][i] = eta
        a, b = rules.engine_inertia
        c["ie"][i] = a + b * car.max_power / 1e3
        c["iw"][i] = 4 * rules.wheel_inertia * (car.wheel_radius / 0.3) ** 3
        c["hl"][i] = rules.cg_height_fraction * car.height / car.wheelbase
        c["bl"][i] = rules.front_weight_fractions[car.drive]
        c["st"][i] = rules.shift_time(car.kind, car.max_power, car.test_mass)
        gear_eta[i] = rules.gear_efficiency_factors(car.kind, ng, g)
        if car.kind == "converter":
            # locked: the pump and turbine turn with the engine
            c["ie"][i] += conv_inertia
        c["ratio_max"][i] = rules.max_speed_over_power_speed[car.fuel]
        drive.append(car.drive)
    # the performance-tyre rule: mu_p by power-to-weight
    c["mu"] = np.asarray(rules.adhesion_coefficients(c["P"], c["m"]), dtype=float)
    tau_car = c["T"] * c["wP"] / c["P"]
    rows = {k: [] for k in ("n", "k", "scale", "cda", "st")}
    both = rules.acceleration_anchor == "both_peaks"
    for cd_f, st_f, other in variants.values():
        torque_anchor = both != other
        # speed anchor: k = w_ref / w_P, s = P / w_ref (P and w_P exact);
        # torque anchor: P and T_max exact, the power peak at w_P tau_shape/tau
        k = w_ref / c["wP"] * (tau_car / tau_shape if torque_anchor else 1.0)
        rows["k"].append(k)
        rows["n"].append(n * k[:, None])
        rows["scale"].append(c["P"] / w_ref)
        rows["cda"].append(c["cda"] * cd_f)
        rows["st"].append(c["st"] * st_f)
    k = np.concatenate(rows["k"])
    tile = lambda a: np.tile(a, nv)  # noqa: E731
    w_p_norm = tile(w_ref)
    # the engine speed limit, idle and launch speeds are fixed fractions of
    # the power-peak speed: in normalized speed the same for every car
    w_max = tile(c["ratio_max"]) * w_p_norm
    w_idle = tile(np.full(nc, rules.idle_speed_rpm * RPM)) * k
    w_idle = np.minimum(w_idle, 0.3 * w_max)
    launch = rules.launch_speed_over_power_speed * w_p_norm
    from drivetrain.constants import AIR_DENSITY

    drives = np.array(drive)
    # f_R(v) = f_0 + f_2 (v / 100 km/h)^2: the v^2 part of the rolling
    # resistance, m g f_2 / (100 km/h)^2, is carried beside the drag (not
    # scaled by the drag variants)
    rolling_v2 = rules.rolling_resistance_speed_coefficient * STANDARD_GRAVITY * c["m"] \
        / (100.0 * KPH) ** 2
    # the converter sizing rule, in real engine speeds, then normalized by k
    stall = rules.converter_stall_speeds(
        c["wP"], rules.idle_speed_rpm * RPM, c["ratio_max"] * c["wP"])
    return dict(
        overall_ratios=np.concatenate(rows["n"]), torque_curve=curve,
        idle_speed=w_idle, max_speed=w_max, vehicle_mass=tile(c["m"]),
        wheel_radius=tile(c["r"]),
        rolling_resistance_coefficient=rules.rolling_resistance_coefficient,
        aerodynamic_coefficient=0.5 * AIR_DENSITY * np.concatenate(rows["cda"])
        + tile(rolling_v2),
        adhesion_coefficient=tile(c["mu"]),
        front_weight_fraction=tile(c["bl"]), cg_height_ratio=tile(c["hl"]),
        driveline_efficiency=tile(c["eta"])[:, None] * np.tile(gear_eta, (nv, 1)),
        engine_inertia=tile(c["ie"]) / k ** 2,
        gearbox_inertia=rules.gearbox_inertia / k[:, None] ** 2,
        wheel_inertia=tile(c["iw"]), torque_scale=np.concatenate(rows["scale"]),
        shift_speed=rules.shift_rule, shift_time=np.concatenate(rows["st"]),
        launch_speed=launch, drives=np.tile(drives, nv), real_gears=tile(real), k=k,
        natural=tile(na),
        converter=dict(
            kinds=np.tile(np.array([car.kind for car in cars]), nv),
            stall_speed=tile(np.atleast_1d(stall)) * k,
            turbine_inertia=conv.turbine_inertia / k ** 2,
            # the launch (to the converter's coupling point) without the
            # open-converter factor: the converter launch carries the slip
            launch_efficiency=tile(c["eta"])[:, None]))


def awd_torque_shares(rules: FleetRules, args):
    r"""Front torque share of every row if it were an all-wheel drive.

    ``rules.awd_torque_split = 'fixed'``: ``rules.awd_front_torque_share``
    for every row. ``'load_following'``: the share that makes both axles
    reach their adhesion limit together (a torque-sensing or electronically
    controlled centre coupling sends the torque to the axle that has the
    grip): with the front axle load of Eq. (4.15) at the adhesion-limited
    tractive force :math:`F_T = \mu_p W`,

    .. math::

        s^* = rac{N_{f0}}{W} - \mu_p rac{h}{l}, \qquad
        rac{N_{f0}}{W} = rac{b}{l} + f_R rac{h}{l},

    for which the two bounds of Eqs. (4.19)–(4.20) (Problem 4.6) coincide
    at :math:`F_T = \mu_p W` (level road, drag neglected in the load
    transfer, as in the batch engine); held within [0.05, 0.95].

    Parameters
    ----------
    rules : FleetRules
        The split rule and the fixed share. [-]
    args : dict
        :func:`fleet_arrays` output (``front_weight_fraction``,
        ``cg_height_ratio``, ``adhesion_coefficient``,
        ``rolling_resistance_coefficient`` per row). [-]

    Returns
    -------
    ndarray
        Front torque share per row. [-]
    """
    bl = np.asarray(args["front_weight_fraction"], dtype=float)
    if rules.awd_torque_split == "fixed":
        return np.full_like(bl, rules.awd_front_torque_share)
    hl = np.asarray(args["cg_height_ratio"], dtype=float)
    mu = np.asarray(args["adhesion_coefficient"], dtype=float) * np.ones_like(bl)
    f_r = args["rolling_resistance_coefficient"]
    return np.clip(bl + f_r * hl - mu * hl, 0.05, 0.95)


def power_law_fit(mass_over_power, time):
    r"""Fit :math:`t = a (m/P)^b` by least squares in logs.

    Parameters
    ----------
    mass_over_power : array_like
        Test mass over peak power. [kg/kW]
    time : array_like
        Published 0–100 km/h times. [s]

    Returns
    -------
    tuple of float
        (a, b). [s, -]

    Notes
    -----
    With fewer than two distinct values of :math:`m/P` the exponent is
    fixed at 1 (:math:`a` the geometric mean of :math:`t P/m`).

    Examples
    --------
    >>> a, b = power_law_fit([5.0, 10.0, 20.0], [4.0, 8.0, 16.0])
    >>> round(a, 6), round(b, 6)
    (0.8, 1.0)
    """
    x = np.log(np.asarray(mass_over_power, dtype=float))
    y = np.log(np.asarray(time, dtype=float))
    if x.size < 2 or np.ptp(x) == 0:
        # one distinct m/P cannot fix an exponent: proportional, b = 1
        return float(math.exp(np.mean(y - x))), 1.0
    b, ln_a = np.polyfit(x, y, 1)
    return float(math.exp(ln_a)), float(b)


def score(predicted, published):
    """Mean absolute percentage error and bias (mean signed error) [%].

    >>> score([11.0, 9.0], [10.0, 10.0])
    {'n': 2, 'mape_pct': 10.0, 'bias_pct': 0.0}
    """
    p = np.asarray(predicted, dtype=float)
    q = np.asarray(published, dtype=float)
    if p.size == 0:
        return {"n": 0, "mape_pct": None, "bias_pct": None}
    e = (p - q) / q * 100.0
    return {"n": int(p.size), "mape_pct": float(np.mean(np.abs(e))),
            "bias_pct": float(np.mean(e))}


@dataclass(frozen=True, repr=False)
class ValidationResult(Result):
    """Per-car predictions, the aggregate scores and the assumptions.

    ``rows`` has one dict per car (table values, predictions, errors [%],
    error bar, flags); ``aggregate`` the scores by split, each for the model
    and the power law; ``power_law`` the fit (a, b); ``assumptions`` the rules.
    """

    REPR_FIELDS = ("source",)
    source: str
    rows: list
    aggregate: dict
    power_law: dict
    worst: list
    cross_validation: dict
    assumptions: list
    skipped: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    targets: list = field(default_factory=list)
    chosen_on_table: list = field(default_factory=list)


class FleetValidation:
    """Validate the full-throttle model against a fleet table.

    Parameters
    ----------
    table : FleetTable
        Parsed table (:func:`drivetrain.schemas.fleet.parse_fleet`).
    rules : FleetRules, optional
        Estimation rules; default those the table was parsed with.
    """

    def __init__(self, table: FleetTable, rules: FleetRules | None = None):
        if not isinstance(table, FleetTable) or not table.cars:
            raise ParameterError("table must be a FleetTable with at least one car",
                                 field="table", value=type(table).__name__,
                                 rule="a parsed fleet table")
        self.table = table
        self.rules = rules or FleetRules()
        self.results = None

    def predictions(self):
        """(0–100 km/h times per variant, top speeds) of every car.

        Returns
        -------
        times : dict
            variant → array of 0–100 km/h times per car. [s]
        top : ndarray
            Predicted top speed per car (balance speed or speed limit). [m/s]
        """
        cars = self.table.cars
        args = fleet_arrays(cars, self.rules)
        drives = args.pop("drives")
        real = args.pop("real_gears")
        args.pop("k")
        args_natural = args.pop("natural")
        conv = args.pop("converter")
        # FWD and RWD are the all-wheel-drive bound with front torque share 1
        # and 0 (axle_loads.max_tractive_force): one call for every layout
        share = np.select([drives == "fwd", drives == "rwd"], [1.0, 0.0],
                          awd_torque_shares(self.rules, args))[:, None]
        launch = self._launches(args, share, **conv)
        args.pop("launch_speed")
        res = acceleration_performance(drive="awd", front_torque_share=share,
                                       launch=launch, **args)
        t = np.where(res.speed_reached, res.time_to_speed, np.inf)
        nc = len(cars)
        times = {name: t[j * nc:(j + 1) * nc] for j, name in enumerate(VARIANTS)}
        # the top speed through the power peak (reached near it): the rows of
        # the variant with the power-peak anchor
        j = 0 if self.rules.acceleration_anchor == "power_peak" else list(
            VARIANTS).index(POWER_PEAK_VARIANT)
        base = slice(j * nc, (j + 1) * nc)
        top = np.zeros(nc)
        natural = args_natural[base]
        for group in (np.flatnonzero(~natural), np.flatnonzero(natural)):
            # one call per shape: each shape's own speed range (the turbocharged
            # and the naturally aspirated rows lie at separate ranges)
            if group.size:
                top[group] = self._top_speeds(args, base, group, real)
        return times, top

    @staticmethod
    def _top_speeds(args, base, group, real):
        """Top speed of the rows `group` of the variant rows `base` [m/s]."""
        rows = np.arange(base.start, base.stop)[group]
        n = args["overall_ratios"][rows]
        # the balance speed on the widest speed range of these cars, then
        # capped at each car's own limit (a balance above the limit means the
        # car reaches the limit): top_speeds_per_gear takes scalar engine speeds
        w_max = args["max_speed"][rows][:, None]
        per_gear, _ = top_speeds_per_gear(
            n, args["torque_curve"], float(args["idle_speed"][rows].min()),
            float(w_max.max()), args["vehicle_mass"][rows],
            args["wheel_radius"][rows], args["rolling_resistance_coefficient"],
            args["aerodynamic_coefficient"][rows],
            args["driveline_efficiency"][rows] * args["torque_scale"][rows][:, None])
        limit = args["wheel_radius"][rows][:, None] * w_max / n
        per_gear = np.minimum(per_gear, limit)
        mask = np.arange(n.shape[1])[None, :] < real[rows][:, None]
        return np.where(mask, per_gear, 0.0).max(axis=1)

    def _launches(self, args, share, kinds, stall_speed, turbine_inertia,
                  launch_efficiency=None):
        r"""The launch of every row: the slipping clutch (manual, DCT, CVT
        stand-in) or the quasi-static converter launch (converter rows).

        The generic converter (:func:`generic_converter`) is scaled
        to each engine by its absorption, so that the stall speed (ν = 0)
        lands at ``stall_speed`` (normalized engine speed): with the engine
        torque :math:`s\,f(\omega)` of the row, :math:`a = s f(\omega_s) /
        (c(0)\,\omega_s^2)`; lock-up at the rule's speed ratio."""
        keys = ("overall_ratios", "torque_curve", "idle_speed", "max_speed",
                "vehicle_mass", "wheel_radius", "rolling_resistance_coefficient",
                "aerodynamic_coefficient", "adhesion_coefficient",
                "front_weight_fraction", "cg_height_ratio")
        common = {k: args[k] for k in keys}
        eta = args["driveline_efficiency"] if launch_efficiency is None \
            else launch_efficiency
        common.update(drive="awd", front_torque_share=share,
                      driveline_efficiency=eta,
                      gearbox_inertia=args["gearbox_inertia"],
                      wheel_inertia=args["wheel_inertia"])
        clutch = slipping_clutch_launch(
            args["launch_speed"] * np.ones(len(kinds)), **common,
            torque_scale=args["torque_scale"])
        clutch = LaunchResult(*(np.asarray(a) for a in clutch))
        conv = kinds == "converter"
        if not np.any(conv):
            return clutch
        ci = np.flatnonzero(conv)
        sub = {k: (v[ci] if isinstance(v, np.ndarray) and v.ndim >= 1
                   and v.shape[0] == len(kinds) else v) for k, v in common.items()}
        ch = generic_converter(self.rules).characteristic
        w_s = stall_speed[ci][:, None]
        s = args["torque_scale"][ci][:, None]
        c0 = float(absorption_at(ch, 0.0))
        a = s * np.asarray(args["torque_curve"](w_s)) / (c0 * w_s ** 2)
        lau = converter_launch(ch, torque_scale=s, absorption_scale=a,
                               turbine_inertia=turbine_inertia[ci],
                               lockup_speed_ratio=self.rules.converter_lockup_speed_ratio,
                               **sub)
        out = [np.array(x, copy=True) for x in clutch]
        for j, x in enumerate(lau):
            out[j][ci] = x
        return LaunchResult(*out)

    def run(self):
        """Run every car, score, and keep a :class:`ValidationResult` in ``.results``."""
        cars = self.table.cars
        times, top = self.predictions()
        t0 = times["base"]
        pub_t = np.array([c.time_0_100 for c in cars])
        pub_v = np.array([c.top_speed for c in cars])
        m_over_p = np.array([c.test_mass / (c.max_power / 1e3) for c in cars])
        a, b = power_law_fit(m_over_p, pub_t)
        t_pl = a * m_over_p ** b
        share = {}
        for fac, names in FACTORS.items():
            share[fac] = np.max([np.abs(times[v] - t0) for v in names], axis=0)
        bar = np.sqrt(sum(s ** 2 for s in share.values()))
        # the unmarked-limit rule (a rule of the data): round published top
        # speeds far below the power-limited prediction are limits
        marked = np.array([c.speed_limited for c in cars], dtype=bool)
        unmarked = ~marked & self.rules.unmarked_limits(pub_v, top)
        rows = []
        for i, c in enumerate(cars):
            err = (t0[i] - pub_t[i]) / pub_t[i] * 100 if np.isfinite(t0[i]) else None
            v_err = (top[i] - pub_v[i]) / pub_v[i] * 100
            rows.append({
                "row": c.row, "id": c.id, "name": c.name, "fuel": c.fuel,
                "drive": c.drive, "body": c.body, "transmission": c.transmission,
                "automatic_type": c.automatic_type, "gears": c.gear_count,
                "two_final_drives": c.two_final_drives,
                "final_drives": list(c.final_drives),
                "max_power_kw": c.max_power / 1e3,
                "max_torque_nm": c.max_torque,
                "test_mass_kg": c.test_mass,
                "published_0_100_s": c.time_0_100,
                "predicted_0_100_s": float(t0[i]) if np.isfinite(t0[i]) else None,
                "error_0_100_pct": err,
                "error_bar_0_100_s": float(bar[i]),
                "sensitivity_0_100_s": {f: float(s[i]) for f, s in share.items()},
                "power_law_0_100_s": float(t_pl[i]),
                "power_law_error_pct": float((t_pl[i] - pub_t[i]) / pub_t[i] * 100),
                "published_top_speed_kph": pub_v[i] / KPH,
                "predicted_top_speed_kph": float(top[i] / KPH),
                "error_top_speed_pct": float(v_err),
                "top_speed_limited": bool(marked[i] or unmarked[i]),
                "top_speed_unmarked_limit": bool(unmarked[i]),
                "stand_in": c.automatic_type == "cvt",
                "likely_reason": _reason(c, err, share, i),
            })
        agg = aggregate(rows)
        worst = sorted((r for r in rows if r["error_0_100_pct"] is not None),
                       key=lambda r: -abs(r["error_0_100_pct"]))[:10]
        notes = [
            f"{int(marked.sum())} top speeds at an electronic limit (marked in "
            "the table, or " + ", ".join(f"{v:g}" for v in self.rules.speed_limit_kph)
            + " km/h) are excluded from the top-speed score",
        ]
        if unmarked.any():
            notes.append(
                f"{int(unmarked.sum())} more excluded by the unmarked-limit rule (a "
                "rule of the data, not physics: a published top speed that is a "
                f"multiple of {self.rules.unmarked_limit_step_kph:g} km/h that the "
                "power-limited prediction exceeds by more than "
                f"{100 * self.rules.unmarked_limit_margin:g} %): "
                + ", ".join(f"{c.id} ({c.top_speed / KPH:.0f} km/h, predicted "
                            f"{top[i] / KPH:.0f})" for i, c in enumerate(cars)
                            if unmarked[i]))
        if any(r["stand_in"] for r in rows):
            notes.append(
                f"{sum(r['stand_in'] for r in rows)} CVT automatics run through "
                "the stepped stand-in (flagged stand_in): no CVT model in the batch")
        self.results = ValidationResult(
            source=self.table.source, rows=rows, aggregate=agg,
            power_law={"a": a, "b": b, "mass": "test mass [kg]",
                       "power": "peak power [kW]",
                       "fitted_on": f"the {len(rows)} rows of this table"},
            worst=[{"id": r["id"], "name": r["name"],
                    "car": r["name"].removeprefix(f"{r['id']} "),
                    "error_0_100_pct": r["error_0_100_pct"],
                    "likely_reason": r["likely_reason"]} for r in worst],
            cross_validation=cross_validate(
                m_over_p, pub_t, t0, top_speed=(
                    top, pub_v, ~(marked | unmarked))),
            assumptions=self.rules.assumptions(), skipped=list(self.table.skipped),
            notes=notes, targets=targets(agg),
            chosen_on_table=self.rules.chosen_on_table())
        return self


def _reason(car, err, share, i):
    """A likely reason for a large error, from the car's own numbers."""
    if err is None:
        return "the model does not reach 100 km/h"
    tau = car.max_torque * car.max_power_speed / car.max_power
    dominant = max(share, key=lambda f: share[f][i])
    if tau < 1.0:
        return ("catalogue torque below the torque at the power peak (P/ω_P): "
                "inconsistent peaks")
    if abs(tau - 1.2) > 0.25 and dominant == "curve_shape":
        return f"full-load shape: T_max/T_P = {tau:.2f} far from the shape's 1.2"
    if car.automatic_type == "cvt":
        return "CVT run with the stepped stand-in"
    if car.automatic_type == "converter" and err > 8 \
            and car.max_power / car.test_mass >= 200:
        return ("classified converter by rule (one ratio set, top ratio not below "
                "the DCT bound): at this power-to-weight likely a DCT with launch "
                "control")
    if car.automatic_type == "converter" and err > 8:
        return "converter launch: generic converter (stall speed and lock-up by rule)"
    if car.drive != "awd" and err < -8 and car.max_torque / car.test_mass > 0.2:
        return "traction-limited launch (wheel spin, launch control not modelled)"
    return f"most sensitive to {dominant.replace('_', ' ')}"


SPLITS = ("transmission", "kind", "drive", "fuel")

#: the targets of issue 16: (split, group, score, quantity, rule, bound) —
#: quantity 'mape'/'abs_bias' of the 0–100 km/h time, 'top_mape' of the top
#: speed, 'margin': the power law's MAPE minus the model's (every split)
TARGETS = (
    ("kind", "manual", "time_0_100", "mape_pct", "<=", 4.0),
    ("kind", "manual", "time_0_100", "abs_bias_pct", "<=", 1.5),
    ("transmission", "automatic", "time_0_100", "mape_pct", "<=", 5.0),
    ("all", "all", "top_speed", "mape_pct", "<=", 3.0),
)
#: the model beats the power law by at least this many points on every split
POWER_LAW_MARGIN = 1.5


def targets(agg):
    """Each target of issue 16 with the value reached and whether it is met.

    Parameters
    ----------
    agg : dict
        :func:`aggregate` of the rows.

    Returns
    -------
    list of dict
        ``split``, ``group``, ``quantity``, ``target`` (text), ``value`` [%]
        and ``met`` (None where the group is absent or has no score).
    """
    out = []

    def entry(split, group, quantity, value, rule, bound):
        met = None if value is None else bool(
            value <= bound if rule == "<=" else value >= bound)
        out.append({"split": split, "group": group, "quantity": quantity,
                    "target": f"{rule} {bound:g}", "value": value, "met": met})

    for split, group, block, qty, rule, bound in TARGETS:
        b = agg["all"] if split == "all" else agg.get(split, {}).get(group)
        sc = None if b is None else b[block]
        v = None if sc is None else (abs(sc["bias_pct"]) if qty == "abs_bias_pct"
                                     and sc["bias_pct"] is not None else sc.get(qty))
        name = ("0–100 " if block == "time_0_100" else "top speed ") + (
            "|bias| %" if qty == "abs_bias_pct" else "MAPE %")
        entry(split, group, name, v, rule, bound)
    groups = [("all", "all", agg["all"])] + [
        (split, g, b) for split in SPLITS for g, b in agg[split].items()]
    for split, g, b in groups:
        m, p = b["time_0_100"]["mape_pct"], b["power_law"]["mape_pct"]
        entry(split, g, "power law MAPE − model MAPE (points)",
              None if m is None or p is None else p - m, ">=", POWER_LAW_MARGIN)
    return out


def aggregate(rows):
    """Scores of the model and of the power law, overall and by split.

    Parameters
    ----------
    rows : list of dict
        Per-car rows of :class:`ValidationResult`.

    Returns
    -------
    dict
        ``{'all': {...}, 'transmission': {'manual': {...}, ...}, ...}``; each
        entry has ``time_0_100`` (model), ``power_law`` and ``top_speed``
        scores (:func:`score`).
    """
    def block(sel):
        ok = [r for r in sel if r["predicted_0_100_s"] is not None]
        scored = [r for r in sel if not r["top_speed_limited"]]
        return {
            "cars": len(sel),
            "time_0_100": score([r["predicted_0_100_s"] for r in ok],
                                [r["published_0_100_s"] for r in ok]),
            "not_reached": len(sel) - len(ok),
            "power_law": score([r["power_law_0_100_s"] for r in sel],
                               [r["published_0_100_s"] for r in sel]),
            "top_speed": score([r["predicted_top_speed_kph"] for r in scored],
                               [r["published_top_speed_kph"] for r in scored]),
            "top_speed_excluded_limited": len(sel) - len(scored),
            "top_speed_excluded_unmarked": sum(
                bool(r.get("top_speed_unmarked_limit")) for r in sel),
        }

    out = {"all": block(rows)}
    for split in SPLITS:
        key = (lambda r: r["automatic_type"] or "manual") if split == "kind" else (
            lambda r, s=split: r[s])
        groups = sorted({key(r) for r in rows})
        out[split] = {gname: block([r for r in rows if key(r) == gname])
                      for gname in groups}
    return out


def cross_validate(m_over_p, published, predicted, seed=0, top_speed=None):
    """Two-fold check: the power law fitted on one half, scored on the other.

    The model's rules are generic (the same for every car), so its score on
    either half is the check that a rule helps both halves: a change that
    helps one half and hurts the other is a fit to that half
    (``FleetRules.chosen_on_table`` lists the constants picked on the
    table); the power law's fitted constants are scored out of sample.
    Halves by a seeded permutation.

    Parameters
    ----------
    m_over_p : ndarray
        Test mass over peak power per car. [kg/kW]
    published, predicted : ndarray
        Published and predicted 0–100 km/h times per car. [s]
    seed : int, default 0
        Seed of the permutation. [-]
    top_speed : tuple of ndarray, optional
        (predicted, published, scored mask) of the top speeds: each half's
        top-speed MAPE of the scored cars is added. [m/s, m/s, -]

    Returns
    -------
    dict
        MAPE [%] of each half for the model and the power law (fit on the
        other half), and the model's top-speed MAPE of each half.
    """
    rng = np.random.default_rng(seed)
    idx = rng.permutation(len(published))
    halves = (idx[: len(idx) // 2], idx[len(idx) // 2:])
    out = []
    if min(h.size for h in halves) < 2:
        return {"folds": [], "seed": seed,
                "note": "fewer than 4 rows: no two-fold check"}
    for j, test in enumerate(halves):
        train = halves[1 - j]
        a, b = power_law_fit(m_over_p[train], published[train])
        ok = test[np.isfinite(predicted[test])]
        out.append({
            "test_rows": int(test.size),
            "model_mape_pct": score(predicted[ok], published[ok])["mape_pct"],
            "power_law_fit_on_other_half": {"a": a, "b": b},
            "power_law_mape_pct": score(a * m_over_p[test] ** b,
                                        published[test])["mape_pct"],
        })
        if top_speed is not None:
            v_pred, v_pub, scored = (np.asarray(x) for x in top_speed)
            sel = test[scored[test].astype(bool)]
            out[-1]["model_top_speed_mape_pct"] = score(v_pred[sel],
                                                        v_pub[sel])["mape_pct"]
    return {"folds": out, "seed": seed,
            "note": "model rules are generic (the same for every car); the "
                    "constants chosen on the table are listed apart"}
