r"""A table of real cars (CSV) → one record per car with its estimated quantities.

The table format is that of the JRC ``co2mpas_driver`` database
(``EuroSegmentCar.csv``), documented in ``docs/fleet-table.md``: one header row,
one car per row, the columns of :data:`COLUMNS` (others are ignored). Each row
becomes a :class:`FleetCar`: what the table says (peak power and torque with
their speeds, ratios, final drive, rolling radius, masses, frontal area, body,
drive, fuel, published 0–100 km/h and top speed) converted to SI, and every
quantity the table lacks estimated by a rule of :class:`FleetRules` (stated
there, listed by :meth:`FleetRules.assumptions`).

Hardening as for the TOML inputs: a row whose value does not parse or breaks a
rule is skipped with a :class:`~drivetrain.exceptions.RangeWarning` that names
the file, the row (data line) and id, the column, the value as written and the
rule, and is counted (:attr:`FleetTable.skipped`); a table without one usable
row is an :class:`~drivetrain.exceptions.InputFileError` (one line).

Ratio strings
-------------
``[4.1- 2.16- 1.34- 0.97- 0.77]``: ratios separated by ``-`` (or ``,``/``;``).
Where the list does not decrease (``[3.77- 2.37- 1.58- 1.11- 1.14- 0.94-
0.78]``), it is two ratio sets on two output shafts, as in dual-clutch boxes
and some transaxles, each set decreasing (:func:`split_ratio_sets`). The
table's one final drive belongs to the set of the top gears (checked against
the column ``RPM at 120 km/h``: :func:`implied_top_final_drive`); the other
set's final drive is not given and is estimated so that the overall ratio of
the set's last gear is the geometric mean of its neighbours' (the step into
the second shaft continues the progression, :func:`first_set_final_drive`).
"""

from __future__ import annotations

import csv
import io
import itertools
import math
import re
import warnings
from dataclasses import dataclass, field, fields

import numpy as np

from drivetrain.exceptions import InputFileError, ParameterError, RangeWarning
from drivetrain.schemas._source import csv_cell
from drivetrain.units import KPH, RPM

__all__ = [
    "COLUMNS",
    "FleetCar",
    "FleetRules",
    "FleetTable",
    "classify_automatic",
    "first_set_final_drive",
    "implied_top_final_drive",
    "parse_fleet",
    "parse_ratios",
    "split_ratio_sets",
]

#: field → (column of the table, unit multiplied to SI, required)
COLUMNS = {
    "id": ("Category-Item", None, False),
    "segment": ("Class-Euro standard car segments", None, False),
    "fuel": ("Drive-Fuel", None, True),
    "drive": ("Drive-Wheel drive", None, True),
    "body": ("General Specifications-Carbody", None, True),
    "transmission": ("General Specifications-Transmission", None, True),
    "max_power": ("Fuel Engine-Max power", 1e3, True),              # kW
    "max_power_speed": ("Fuel Engine-Max power RPM", RPM, True),    # rpm
    "max_torque": ("Fuel Engine-Max torque", 1.0, True),            # N·m
    "max_torque_speed": ("Fuel Engine-Max torque RPM", RPM, True),  # rpm
    "turbo": ("Fuel Engine-Turbo", None, False),
    "gear_ratios": ("Transmission  / Gear ratio-Gear Box Ratios", None, True),
    "final_drive_ratio": ("Transmission  / Gear ratio-Final drive", 1.0, True),
    "rpm_at_120": ("Transmission  / Gear ratio-RPM at 120 km/h (theoretical)",
                   RPM, False),
    "wheel_radius": ("Chassis-Rolling Radius Dynamic", 1e-3, True),  # mm
    "empty_mass": ("Weights-Empty mass", 1.0, True),                # kg
    "running_order_mass": ("Weights-Running order mass", 1.0, False),
    "frontal_area": ("Exterior sizes-Frontal area", 1.0, True),     # m²
    "width": ("Exterior sizes-Width", 1.0, False),                  # m
    "height": ("Exterior sizes-Height", 1.0, True),                 # m
    "wheelbase": ("Exterior sizes-Wheelbase", 1.0, True),           # m
    "time_0_100": ("Performance-Acceleration 0-100 km/h", 1.0, True),   # s
    "top_speed": ("Performance-Top speed", KPH, True),              # km/h
    "speed_limited": ("Performance-Top speed limited", None, False),
    "automatic_type": ("General Specifications-Automatic type", None, False),
}

#: plausible ranges of the table's numbers, in the units of the table
LIMITS = {
    "max_power": (5.0, 1500.0), "max_power_speed": (1500.0, 12000.0),
    "max_torque": (20.0, 2500.0), "max_torque_speed": (800.0, 12000.0),
    "final_drive_ratio": (1.5, 8.0), "rpm_at_120": (800.0, 8000.0),
    "wheel_radius": (200.0, 500.0), "empty_mass": (400.0, 4000.0),
    "running_order_mass": (400.0, 4100.0),
    "frontal_area": (1.0, 6.0), "width": (1.2, 2.5), "height": (0.9, 2.5),
    "wheelbase": (1.5, 4.0), "time_0_100": (1.5, 40.0), "top_speed": (60.0, 450.0),
}

DRIVES = {"front": "fwd", "rear": "rwd", "front+rear": "awd", "fwd": "fwd",
          "rwd": "rwd", "awd": "awd", "4wd": "awd"}
TRANSMISSIONS = ("manual", "automatic")
AUTOMATIC_TYPES = ("converter", "dct", "cvt")
FUELS = ("petrol", "diesel")
#: the 'Turbo' column's values
TURBO = {"yes": True, "no": False, "true": True, "false": False, "1": True, "0": False}
#: scalings of the normalized full-load shape to a car (FleetRules.acceleration_anchor)
ANCHORS = ("both_peaks", "power_peak")
#: torque split rules of an all-wheel drive (FleetRules.awd_torque_split)
AWD_SPLITS = ("load_following", "fixed")


@dataclass(frozen=True)
class FleetRules:
    r"""The rules that estimate what a fleet table does not give.

    Every field is a stated generic value or rule, the same for every car (no
    per-car fit); :meth:`assumptions` lists them as text for the report.

    Parameters
    ----------
    mass_column : {'running_order_mass', 'empty_mass'}, default 'running_order_mass'
        Mass of the table the test mass starts from: the EU mass in running
        order (empty with fluids, 90 % fuel and a 75 kg driver). [-]
    test_load : float, default 75
        Added to it: a second occupant (or the instrumentation) of a
        magazine/manufacturer acceleration run. [kg]
    drag_coefficients : dict, default by body type
        Drag coefficient :math:`C_d` by body type (typical 2005–2015 values). [-]
    area_fill : float, default 0.84
        Frontal area over the table's 'frontal area', which is width × height
        (the bounding rectangle: checked on the rows). [-]
    rolling_resistance_coefficient : float, default 0.010
        :math:`f_0`, the speed-independent part of the rolling resistance
        coefficient of passenger-car tyres on dry asphalt (the mean
        rolling-resistance coefficient of passenger tyres, about 0.010, of
        the TRB 2006 tyre survey). [-]
    rolling_resistance_speed_coefficient : float, default 0.0015
        :math:`f_2`: the rolling resistance coefficient rises with speed as
        :math:`f_R(v) = f_0 + f_2 (v / 100\,\mathrm{km/h})^2` (the
        quadratic form of Wong and of SAE J2452 coast-down fits; tyre
        hysteresis grows with the deformation frequency), carried in the
        batch as a :math:`v^2` term beside the drag,
        :math:`f_2 m g / (100\,\mathrm{km/h})^2` (:meth:`rolling_resistance`).
        Between Wong's radial-ply value (about 0.0004) and the pressure
        formula :math:`0.0095/p` at :math:`p` = 2.5 bar (0.0038); chosen on
        the table. [-]
    adhesion_coefficient : float, default 1.0
        Peak :math:`\mu_p` of a dry test track with ordinary (touring) tyres. [-]
    performance_tyre_adhesion : float, default 1.15
        Peak :math:`\mu_p` of the ultra-high-performance summer tyres that
        cars of high power-to-weight wear (1.1–1.2 on dry asphalt: the middle
        value), used where :math:`P_{max}/m \ge`
        ``performance_tyre_power_to_mass`` (:meth:`adhesion_coefficients`). [-]
    performance_tyre_power_to_mass : float, default 150
        The power-to-weight from which a car is taken to wear performance
        tyres (chosen on the table among 120, 150 and 180). [W/kg]
    cg_height_fraction : float, default 0.37
        CG height over the vehicle height. [-]
    front_weight_fractions : dict
        Static front share of the weight by drive layout. [-]
    awd_front_torque_share : float, default 0.45
        Front share of the drive torque of an all-wheel drive. [-]
    awd_torque_split : {'fixed', 'load_following'}, default 'fixed'
        'fixed': the share above; 'load_following': the share follows the
        dynamic axle loads at the grip limit (a torque-sensing or controlled
        centre coupling), so both axles reach :math:`\mu_p` together
        (:func:`drivetrain.workflows.validation.awd_torque_shares`). Not the
        default: it helped one half of the table's two-fold check and hurt
        the other. [-]
    driveline_efficiencies : dict
        Driveline efficiency by drive layout (manual box; an automatic's
        factor below multiplies it). [-]
    automatic_efficiency : dict
        Factor on the driveline efficiency by automatic type (converter
        pump losses with the lock-up clutch open at full throttle). [-]
    engine_inertia : tuple of float, default (0.06, 0.6e-3)
        Engine + flywheel inertia :math:`a + b P_{max}` with P in kW. [kg·m²]
    gearbox_inertia : float, default 0.015
        Clutch plate and gearbox referred to its input. [kg·m²]
    wheel_inertia : float, default 0.85
        One wheel with tyre and brake disc at 0.3 m radius, scaled by
        :math:`(r/0.3)^3`; four wheels. [kg·m²]
    shift_times : dict
        Torque interruption of an upshift by transmission ('manual',
        'converter', 'dct', 'cvt'): a converter automatic shifts under power
        (0); a DCT hands the torque over from one clutch to the other in about
        0.1 s with linear ramps, half of which is lost drive (0.05 s), then
        pulls the engine down to the new gear's speed in an inertia phase of
        about 0.2 s during which production DCT controls cut the engine torque
        to about half (ignition-retard torque intervention, for clutch
        energy and shift comfort), another 0.1 s of lost drive: 0.15 s in
        all (stated, not fitted). [s]
    shift_rule : {'optimal', 'max_speed'}, default 'optimal'
        Upshift rule of :data:`drivetrain.shifting.rules.SHIFT_RULES`.
    idle_speed_rpm : float, default 800
        Idle speed. [rpm]
    max_speed_over_power_speed : dict
        Engine speed limit (cut-off) over the speed of maximum power, by fuel. [-]
    launch_speed_over_power_speed : float, default 0.55
        Engine speed held while the clutch slips at launch, over the speed of
        maximum power; a converter launches at its stall speed (the same
        fraction is the stand-in until the converter model exists). [-]
    speed_limit_kph : tuple of float, default (250,)
        Published top speeds taken as electronic limits. [km/h]
    converter : str, default 'passenger_car_4speed_automatic'
        Library converter of every converter automatic (the generic
        converter), scaled to each engine by its capacity factor. [-]
    converter_stall_speed_over_power_speed : float, default 0.45
        The scaling rule where ``converter_stall_speed_rpm`` is None: the
        stall speed (ν = 0, full throttle) lands at this fraction of the
        speed of maximum power. [-]
    converter_stall_speed_rpm : float or None, default 2300
        The scaling rule: the converter is sized (its capacity factor K) so
        that the stall speed lands at this engine speed, the middle of the
        typical 2000–2600 rpm of passenger-car converters (a converter is
        matched to the vehicle's launch, not to the engine's rated speed;
        the fraction rule put a naturally aspirated 6500 rpm engine's stall
        at 2900 rpm), held within [1.25 × idle, 0.8 × the speed limit]
        (:meth:`converter_stall_speeds`). [rpm]
    converter_lockup_speed_ratio : float or None, default None
        Speed ratio at which the lock-up clutch closes in first gear; None:
        the converter's coupling point. [-]
    acceleration_anchor : {'both_peaks', 'power_peak'}, default 'both_peaks'
        How the normalized full-load shape is scaled to a car for the 0–100
        km/h run: through both catalogue values (:math:`P_{max}` and
        :math:`T_{max}`; the power peak's speed moves by
        :math:`\tau_{shape}/\tau`, :math:`\tau = T_{max}\omega_P/P_{max}`),
        or through the power peak only (:math:`P_{max}` at
        :math:`\omega_P`). A full-throttle launch and the low gears run on
        the torque plateau, so the catalogue torque is the quantity that
        sets them (the issue's "full-load curve through the two peak
        points"); the top speed is reached near the power peak and is always
        computed through it. The other anchor is the curve-shape variant of
        the error bar. [-]
    full_load_shape_by_aspiration : bool, default True
        Naturally aspirated engines run on their own normalized full-load
        shape (``NA_FULL_LOAD_SHAPE`` of :mod:`drivetrain.workflows.validation`:
        a torque peak near 0.65 ω_P, no plateau) and turbocharged ones on the
        plateau shape; False: every engine on the turbocharged shape. [-]
    natural_aspiration_torque_speed_ratio : float, default 0.55
        Where the table's 'Turbo' column is empty: a diesel is turbocharged
        (every passenger-car diesel of the period is), a petrol engine is
        naturally aspirated if its maximum torque comes at or above this
        fraction of the speed of maximum power (a turbocharged engine reaches
        full boost, and its torque plateau, early; the table's naturally
        aspirated engines have a median ω_T/ω_P of 0.65, its turbocharged ones
        0.43; the rule agrees with the column on 91 of the 101 rows). [-]
    """

    mass_column: str = "running_order_mass"
    test_load: float = 75.0
    drag_coefficients: dict = field(default_factory=lambda: {
        "hatchback": 0.32, "sedan": 0.29, "stationwagon": 0.31, "coupe": 0.30,
        "cabriolet": 0.33, "mpv": 0.32, "suv/crossover": 0.35, "other": 0.33})
    area_fill: float = 0.84
    rolling_resistance_coefficient: float = 0.010
    rolling_resistance_speed_coefficient: float = 0.0015
    adhesion_coefficient: float = 1.0
    performance_tyre_adhesion: float = 1.15
    performance_tyre_power_to_mass: float = 150.0
    cg_height_fraction: float = 0.37
    front_weight_fractions: dict = field(default_factory=lambda: {
        "fwd": 0.61, "rwd": 0.50, "awd": 0.55})
    awd_front_torque_share: float = 0.45
    awd_torque_split: str = "fixed"
    driveline_efficiencies: dict = field(default_factory=lambda: {
        "fwd": 0.93, "rwd": 0.91, "awd": 0.89})
    automatic_efficiency: dict = field(default_factory=lambda: {
        "converter": 0.93, "dct": 0.98, "cvt": 0.88})
    engine_inertia: tuple = (0.06, 0.6e-3)
    gearbox_inertia: float = 0.015
    wheel_inertia: float = 0.85
    shift_times: dict = field(default_factory=lambda: {
        "manual": 0.5, "converter": 0.0, "dct": 0.15, "cvt": 0.0})
    shift_rule: str = "optimal"
    idle_speed_rpm: float = 800.0
    max_speed_over_power_speed: dict = field(default_factory=lambda: {
        "petrol": 1.12, "diesel": 1.25})
    launch_speed_over_power_speed: float = 0.55
    speed_limit_kph: tuple = (250.0,)
    converter: str = "passenger_car_4speed_automatic"
    converter_stall_speed_over_power_speed: float = 0.45
    converter_stall_speed_rpm: float | None = 2300.0
    converter_lockup_speed_ratio: float | None = None
    acceleration_anchor: str = "both_peaks"
    full_load_shape_by_aspiration: bool = True
    natural_aspiration_torque_speed_ratio: float = 0.55

    def is_turbocharged(self, fuel, max_torque_speed, max_power_speed):
        """The aspiration rule where the table does not say (see
        ``natural_aspiration_torque_speed_ratio``).

        >>> FleetRules().is_turbocharged("petrol", 4000.0, 6000.0)
        False
        >>> FleetRules().is_turbocharged("diesel", 3000.0, 4000.0)
        True
        """
        if fuel == "diesel":
            return True
        return max_torque_speed / max_power_speed < \
            self.natural_aspiration_torque_speed_ratio

    def __post_init__(self):
        if self.awd_torque_split not in AWD_SPLITS:
            raise ParameterError(
                f"awd_torque_split = {self.awd_torque_split!r}: must be one of "
                f"{AWD_SPLITS}", field="awd_torque_split",
                value=self.awd_torque_split, rule=f"one of {AWD_SPLITS}")
        if self.acceleration_anchor not in ANCHORS:
            raise ParameterError(
                f"acceleration_anchor = {self.acceleration_anchor!r}: must be one "
                f"of {ANCHORS}", field="acceleration_anchor",
                value=self.acceleration_anchor, rule=f"one of {ANCHORS}")
        checks = (
            ("rolling_resistance_coefficient", self.rolling_resistance_coefficient,
             0.0, 0.1, "in [0, 0.1]"),
            ("rolling_resistance_speed_coefficient",
             self.rolling_resistance_speed_coefficient, 0.0, 0.1, "in [0, 0.1]"),
            ("adhesion_coefficient", self.adhesion_coefficient, 0.1, 2.0,
             "in [0.1, 2]"),
            ("performance_tyre_adhesion", self.performance_tyre_adhesion, 0.1, 2.0,
             "in [0.1, 2]"),
            ("performance_tyre_power_to_mass", self.performance_tyre_power_to_mass,
             0.0, math.inf, ">= 0 W/kg"),
            ("converter_stall_speed_rpm", self.converter_stall_speed_rpm, 500.0,
             6000.0, "None or in [500, 6000] rpm"),
        )
        for name, value, lo, hi, rule in checks:
            if value is None and name == "converter_stall_speed_rpm":
                continue
            # a number (not NaN); +inf only where the range allows it
            ok = isinstance(value, int | float) and not math.isnan(value)
            if not ok or not lo <= value <= hi:
                raise ParameterError(f"{name} = {value!r}: must be {rule}",
                                     field=name, value=value, rule=rule)

    def adhesion_coefficients(self, max_power, test_mass):
        r"""Peak adhesion coefficient of each car by the performance-tyre rule.

        Cars whose power-to-weight :math:`P_{max}/m` reaches
        ``performance_tyre_power_to_mass`` wear ultra-high-performance summer
        tyres (:math:`\mu_p` = ``performance_tyre_adhesion``), the others
        touring tyres (``adhesion_coefficient``). The adhesion limit itself,
        with the load transfer of the driven axle under acceleration (CG
        height), is that of Eqs. (4.19)–(4.20) in the batch engine.

        Parameters
        ----------
        max_power : array_like
            Peak engine power :math:`P_{max}`. [W]
        test_mass : array_like
            Test mass :math:`m`. [kg]

        Returns
        -------
        float or ndarray
            :math:`\mu_p` per car. [-]

        Examples
        --------
        >>> FleetRules().adhesion_coefficients([100e3, 300e3], [1500.0, 1500.0])
        array([1.  , 1.15])
        """
        ratio = np.asarray(max_power, dtype=float) / np.asarray(test_mass, dtype=float)
        out = np.where(ratio >= self.performance_tyre_power_to_mass,
                       self.performance_tyre_adhesion, self.adhesion_coefficient)
        return float(out) if out.ndim == 0 else out

    def rolling_resistance(self, speed):
        r"""Rolling resistance coefficient at a speed, :math:`f_0 + f_2 (v/v_{100})^2`.

        Parameters
        ----------
        speed : array_like
            Vehicle speed :math:`v`. [m/s]

        Returns
        -------
        float or ndarray
            :math:`f_R(v)`, :math:`v_{100}` = 100 km/h. [-]

        Notes
        -----
        The road load :math:`m g f_R(v) + \tfrac12\rho C_d A v^2` (Eq. (4.28)
        with a speed-dependent :math:`f_R`) is that of a constant
        :math:`f_0` and the drag coefficient
        :math:`\tfrac12\rho C_d A + f_2 m g / v_{100}^2`, which is how the
        batch call carries it.

        Examples
        --------
        >>> round(FleetRules().rolling_resistance(200 / 3.6), 6)
        0.016
        """
        v = np.asarray(speed, dtype=float) / (100.0 * KPH)
        out = self.rolling_resistance_coefficient \
            + self.rolling_resistance_speed_coefficient * v * v
        return float(out) if out.ndim == 0 else out

    def converter_stall_speeds(self, max_power_speed, idle_speed, max_speed):
        r"""Stall speed of each converter automatic by the sizing rule.

        Parameters
        ----------
        max_power_speed : array_like
            Speed of maximum power :math:`\omega_P`. [rad/s]
        idle_speed : array_like
            Idle speed. [rad/s]
        max_speed : array_like
            Engine speed limit. [rad/s]

        Returns
        -------
        float or ndarray
            ``converter_stall_speed_rpm`` (else the fraction of
            :math:`\omega_P`), held within [1.25 idle, 0.8 limit]. [rad/s]

        Examples
        --------
        >>> w = FleetRules().converter_stall_speeds(6000 * RPM, 800 * RPM, 6720 * RPM)
        >>> round(w / RPM, 6)
        2300.0
        """
        w_p = np.asarray(max_power_speed, dtype=float)
        if self.converter_stall_speed_rpm is None:
            w = self.converter_stall_speed_over_power_speed * w_p
        else:
            w = np.full_like(w_p, self.converter_stall_speed_rpm * RPM)
        out = np.clip(w, 1.25 * np.asarray(idle_speed, dtype=float),
                      0.8 * np.asarray(max_speed, dtype=float))
        return float(out) if out.ndim == 0 else out

    def chosen_on_table(self) -> list[str]:
        """The constants chosen by trying them on the bundled table's rows.

        Not fitted by least squares, but picked (by earlier changes) among a
        few values by their score on the same 101 rows that are scored, so
        the score is not an out-of-sample score for them; the report marks
        them "chosen on the table". The current values are stated.
        """
        st = self.shift_times
        wmax = self.max_speed_over_power_speed
        return [
            f"manual shift time {st['manual']:g} s",
            f"engine speed limit {wmax['petrol']:g} (petrol) / {wmax['diesel']:g} "
            "(diesel) × ω(Pmax)",
            (f"converter stall speed {self.converter_stall_speed_over_power_speed:g}"
             " × ω(Pmax)" if self.converter_stall_speed_rpm is None else
             f"converter stall speed {self.converter_stall_speed_rpm:g} rpm (the "
             "middle of the typical 2000–2600 rpm; 2000–2600 rpm were tried on "
             "the table, 2000 scored best)"),
            f"rolling-resistance speed term {self.rolling_resistance_speed_coefficient:g}"
            " × (v / 100 km/h)² (picked between the literature's 0.0004 and 0.0038)",
            f"performance tyres from {self.performance_tyre_power_to_mass:g} W/kg "
            "(120, 150 and 180 W/kg tried; μ "
            f"{self.performance_tyre_adhesion:g} is the middle of the literature's "
            "1.1–1.2)",
            f"clutch launch speed {self.launch_speed_over_power_speed:g} × ω(Pmax)",
            f"DCT shift time {st['dct']:g} s (argued from a handover and an "
            "inertia phase, but adopted after trying it on the table)",
            f"CG height {self.cg_height_fraction:g} × vehicle height",
            f"frontal area {self.area_fill:g} × width × height",
        ]

    def assumptions(self) -> list[str]:
        """The rules as sentences, for the report and ``--json``."""
        cd = ", ".join(f"{k} {v:g}" for k, v in self.drag_coefficients.items())
        fw = ", ".join(f"{k} {v:g}" for k, v in self.front_weight_fractions.items())
        eta = ", ".join(f"{k} {v:g}" for k, v in self.driveline_efficiencies.items())
        aeta = ", ".join(f"{k} ×{v:g}" for k, v in self.automatic_efficiency.items())
        st = ", ".join(f"{k} {v:g} s" for k, v in self.shift_times.items())
        wmax = ", ".join(f"{k} {v:g}" for k, v in
                         self.max_speed_over_power_speed.items())
        a, b = self.engine_inertia
        return [
            f"test mass = {self.mass_column.replace('_', ' ')} (includes a 75 kg "
            f"driver) + {self.test_load:g} kg (second occupant/instruments)",
            f"drag coefficient by body type: {cd}",
            f"frontal area = {self.area_fill:g} × the table's 'frontal area' "
            "(width × height)",
            f"rolling resistance coefficient f_R(v) = "
            f"{self.rolling_resistance_coefficient:g} + "
            f"{self.rolling_resistance_speed_coefficient:g} × (v / 100 km/h)² "
            "(speed-dependent tyre hysteresis; the v² term is carried beside the "
            "drag)",
            f"adhesion coefficient {self.adhesion_coefficient:g} (dry track, "
            f"touring tyres); {self.performance_tyre_adhesion:g} (ultra-high-"
            "performance summer tyres) for cars of power-to-weight ≥ "
            f"{self.performance_tyre_power_to_mass:g} W/kg; the driven axle's "
            "load with the load transfer under acceleration (CG height), "
            "Eqs. (4.19)–(4.20)",
            f"CG height = {self.cg_height_fraction:g} × vehicle height; static "
            f"front weight share by drive: {fw}; all-wheel drive: "
            + (f"front torque share {self.awd_front_torque_share:g}"
               if self.awd_torque_split == "fixed" else
               "torque split following the dynamic axle loads (both axles at μ)"),
            f"driveline efficiency by drive: {eta}; automatics: {aeta}",
            f"converter automatics: launch from stall through the library "
            f"converter '{self.converter}' with K scaled so that the stall speed "
            + (f"is {self.converter_stall_speed_over_power_speed:g} × ω(Pmax), "
               if self.converter_stall_speed_rpm is None else
               f"is {self.converter_stall_speed_rpm:g} rpm (within 1.25 × idle and "
               "0.8 × the speed limit), ")
            +             "quasi-static (engine and impeller inertia neglected while it slips), "
            "lock-up in first gear at "
            + ("the coupling point" if self.converter_lockup_speed_ratio is None
               else f"ν = {self.converter_lockup_speed_ratio:g}")
            + ", then power-on upshifts; DCTs: clutch launch and short shifts; "
            "CVTs: the stepped stand-in (no CVT model in the batch yet)",
            f"rotating inertias: engine {a:g} + {b:g}·P[kW] kg·m², gearbox "
            f"{self.gearbox_inertia:g} kg·m², wheels 4 × {self.wheel_inertia:g}·"
            "(r/0.3 m)³ kg·m²",
            f"upshift torque interruption: {st}; upshift rule '{self.shift_rule}' "
            "('optimal': where the tractive-force curves cross, or at the speed "
            "limit)",
            f"idle {self.idle_speed_rpm:g} rpm; engine speed limit = ω(Pmax) × "
            f"{wmax} (by fuel); launch with the clutch slipping at "
            f"{self.launch_speed_over_power_speed:g} × ω(Pmax)",
            "full-load curve: the normalized shape of drivetrain.workflows."
            "validation.FULL_LOAD_SHAPE; for the 0–100 km/h run scaled "
            + ("through both catalogue peaks (Pmax and Tmax; the power-peak "
               "speed moves by τ_shape/τ)" if self.acceleration_anchor == "both_peaks"
               else "through the power peak (Pmax at ω(Pmax))")
            + ", for the top speed through the power peak; the other anchor is "
            "the curve-shape variant; "
            + ("naturally aspirated engines on NA_FULL_LOAD_SHAPE (torque peak "
               "1.15 T_P at 0.65 ω(Pmax), no plateau), turbocharged ones on the "
               "plateau shape; the table's 'Turbo' column, else: diesel turbo, "
               "petrol naturally aspirated if ω(Tmax) ≥ "
               f"{self.natural_aspiration_torque_speed_ratio:g} × ω(Pmax)"
               if self.full_load_shape_by_aspiration else
               "every engine on the turbocharged (plateau) shape"),
            "published top speeds of "
            + ", ".join(f"{v:g}" for v in self.speed_limit_kph)
            + " km/h (or marked in the table) are electronic limits and are not "
            "scored",
        ]


@dataclass(frozen=True)
class FleetCar:
    """One usable row of a fleet table: table values in SI, plus estimates.

    Attributes are SI (W, rad/s, N·m, m, kg, s, m/s). ``gear_ratios`` are
    the table's ratios in gear order, ``final_drives`` the final drive of each
    gear (two values where the box has two output shafts), ``overall_ratios``
    their products (strictly decreasing), ``estimates`` the quantities the
    rules gave.
    """

    row: int
    id: str
    name: str
    fuel: str
    drive: str
    body: str
    transmission: str
    automatic_type: str | None
    max_power: float
    max_power_speed: float
    max_torque: float
    max_torque_speed: float
    gear_ratios: tuple
    final_drives: tuple
    overall_ratios: tuple
    two_final_drives: bool
    wheel_radius: float
    empty_mass: float
    test_mass: float
    frontal_area: float
    height: float
    wheelbase: float
    time_0_100: float
    top_speed: float
    speed_limited: bool
    estimates: dict
    turbo: bool = True      #: turbocharged (the table's column, else the rule)

    @property
    def gear_count(self) -> int:
        """Number of forward gears."""
        return len(self.overall_ratios)

    @property
    def kind(self) -> str:
        """'manual' or the automatic's type ('converter', 'dct', 'cvt')."""
        return self.transmission if self.automatic_type is None else self.automatic_type


@dataclass(frozen=True)
class FleetTable:
    """The usable cars of a table and the rows that were skipped."""

    source: str
    cars: tuple
    skipped: tuple = ()     #: one message per skipped row
    rows_read: int = 0

    def to_dict(self) -> dict:
        """JSON-ready summary."""
        return {"source": self.source, "rows_read": self.rows_read,
                "cars": len(self.cars), "skipped": list(self.skipped)}


class _RowError(Exception):
    def __init__(self, column, value, rule):
        super().__init__(f"{column} = {value!r}: {rule}")
        self.column, self.value, self.rule = column, value, rule


_SPLIT = re.compile(r"[-,;/\s]+")


def parse_ratios(text: str) -> tuple[float, ...]:
    """Gear ratios from a ratio string such as ``[4.1- 2.16- 1.34- 0.97- 0.77]``.

    Parameters
    ----------
    text : str
        Ratios in brackets (optional), separated by ``-``, ``,``, ``;`` or space.

    Returns
    -------
    tuple of float
        The ratios in the order written. [-]

    Raises
    ------
    ParameterError
        If a part is not a positive finite number or there is none.

    Examples
    --------
    >>> parse_ratios("[4.1- 2.16- 1.34- 0.97- 0.77]")
    (4.1, 2.16, 1.34, 0.97, 0.77)
    """
    body = str(text).strip()
    if body.startswith("[") and body.endswith("]"):
        body = body[1:-1]
    parts = [p for p in _SPLIT.split(body) if p]
    if not parts:
        raise ParameterError(f"no ratio in {text!r}", field="gear_ratios",
                             value=text, rule="a list like [3.5- 2.1- 1.0]")
    out = []
    for p in parts:
        try:
            x = float(p)
        except ValueError:
            raise ParameterError(f"{p!r} is not a number", field="gear_ratios",
                                 value=text, rule="ratios are numbers") from None
        if not (math.isfinite(x) and 0.2 <= x <= 20.0):
            raise ParameterError(f"ratio {p} is outside [0.2, 20]", field="gear_ratios",
                                 value=text, rule="each ratio in [0.2, 20]")
        out.append(x)
    return tuple(out)


def split_ratio_sets(ratios) -> list[tuple[float, ...]]:
    """Split gear ratios into sets that each strictly decrease.

    A new set starts wherever a ratio is not below the one before (the gears
    of a second output shaft, as in dual-clutch boxes and some transaxles).

    >>> split_ratio_sets((3.77, 2.37, 1.58, 1.11, 1.14, 0.94, 0.78))
    [(3.77, 2.37, 1.58, 1.11), (1.14, 0.94, 0.78)]
    """
    sets, cur = [], [ratios[0]]
    for x in ratios[1:]:
        if x >= cur[-1]:
            sets.append(tuple(cur))
            cur = []
        cur.append(x)
    sets.append(tuple(cur))
    return sets


def first_set_final_drive(first, second, final_drive):
    r"""Final drive of the first ratio set of a two-shaft box (not in the table).

    The overall ratio of the first set's last gear is set to the geometric
    mean of its neighbours', so the step into the second shaft continues the
    progression: :math:`n_f^{(1)} = n_f^{(2)} g_{k+1} g_{k-1} / g_k^2`. With
    one gear in the first set, the step equals the next one.

    Parameters
    ----------
    first, second : sequence of float
        Gearbox ratios of the two sets (each decreasing). [-]
    final_drive : float
        Final drive of the second set (the table's). [-]

    Returns
    -------
    float
        Final drive of the first set. [-]

    Examples
    --------
    >>> round(first_set_final_drive((3.77, 2.37, 1.58, 1.11), (1.14, 0.94, 0.78),
    ...                             3.12), 3)
    4.561
    """
    nxt = second[0] * final_drive
    if len(first) >= 2:
        # g_k fd1 = sqrt(g_{k-1} fd1 * nxt)  ->  fd1 = g_{k-1} nxt / g_k^2
        return first[-2] * nxt / first[-1] ** 2
    step = second[0] / second[1] if len(second) >= 2 else 1.5
    return nxt * step / first[-1]


def implied_top_final_drive(rpm_at_120, top_ratio, wheel_radius):
    """Final drive of the top gear implied by the engine speed at 120 km/h.

    Parameters
    ----------
    rpm_at_120 : float
        Engine speed in top gear at 120 km/h. [rad/s]
    top_ratio : float
        Gearbox ratio of the top gear. [-]
    wheel_radius : float
        Dynamic rolling radius. [m]

    Returns
    -------
    float
        :math:`\\omega r_w / (v\\, g_{top})`. [-]

    >>> round(implied_top_final_drive(2600 * 0.10471975511965977, 0.78, 0.2912), 2)
    3.05
    """
    return rpm_at_120 * wheel_radius / (120 * KPH * top_ratio)


def classify_automatic(ratio_sets, declared=None):
    """Type of an automatic: 'dct', 'cvt' or 'converter', by a stated rule.

    Rule: a type written in the table's column 'Automatic type' wins; else a
    ratio list with two decreasing sets (two output shafts) is a dual-clutch
    box (the two-shaft automatics of the table are VW-group DSGs); a list of
    at most one ratio is a CVT; every other automatic is a torque-converter
    automatic.

    >>> classify_automatic([(3.5, 2.1, 1.3, 0.9), (0.97, 0.78, 0.65)])
    'dct'
    >>> classify_automatic([(4.7, 3.1, 2.1, 1.7, 1.3, 1.0, 0.84, 0.67)])
    'converter'
    """
    if declared:
        return declared
    if len(ratio_sets) >= 2:
        return "dct"
    if len(ratio_sets[0]) <= 1:
        return "cvt"
    return "converter"


def _body(text):
    b = str(text).strip().lower()
    if b.startswith("coup"):        # 'coupé' (and 'coup?' where the é was lost)
        return "coupe"
    return b


def _number(raw, key):
    column, unit, _ = COLUMNS[key]
    try:
        x = float(raw)
    except ValueError:
        raise _RowError(column, raw, "must be a number") from None
    if not math.isfinite(x):
        raise _RowError(column, raw, "must be finite")
    lo, hi = LIMITS[key]
    if not lo <= x <= hi:
        raise _RowError(column, raw, f"must be in [{lo:g}, {hi:g}]")
    return x * unit


def _car(rec, row, rules):
    """One row (dict column → text) as a FleetCar, or _RowError."""
    val = {}
    for key, (column, _unit, required) in COLUMNS.items():
        raw = (rec.get(column) or "").strip()
        if not raw:
            if required:
                raise _RowError(column, raw, "is required")
            val[key] = None
            continue
        val[key] = _number(raw, key) if key in LIMITS else raw
    fuel = val["fuel"].lower()
    if fuel not in FUELS:
        raise _RowError(COLUMNS["fuel"][0], val["fuel"], f"must be one of {FUELS}")
    drive = DRIVES.get(val["drive"].lower())
    if drive is None:
        raise _RowError(COLUMNS["drive"][0], val["drive"],
                        "must be front, rear or front+rear")
    tr = val["transmission"].lower()
    if tr not in TRANSMISSIONS:
        raise _RowError(COLUMNS["transmission"][0], val["transmission"],
                        f"must be one of {TRANSMISSIONS}")
    declared = (val["automatic_type"] or "").lower() or None
    if declared is not None and declared not in AUTOMATIC_TYPES:
        raise _RowError(COLUMNS["automatic_type"][0], val["automatic_type"],
                        f"must be one of {AUTOMATIC_TYPES}")
    col_gb = COLUMNS["gear_ratios"][0]
    try:
        ratios = parse_ratios(val["gear_ratios"])
    except ParameterError as exc:
        raise _RowError(col_gb, val["gear_ratios"], exc.rule or str(exc)) from None
    sets = split_ratio_sets(ratios)
    if len(sets) > 2:
        raise _RowError(col_gb, val["gear_ratios"],
                        "must decrease, or be two decreasing sets (two shafts)")
    if val["max_torque_speed"] >= val["max_power_speed"]:
        raise _RowError(COLUMNS["max_torque_speed"][0],
                        rec.get(COLUMNS["max_torque_speed"][0]),
                        "must be below the speed of maximum power")
    fd = val["final_drive_ratio"]
    est = {}
    if len(sets) == 2:
        fd1 = first_set_final_drive(sets[0], sets[1], fd)
        finals = (fd1,) * len(sets[0]) + (fd,) * len(sets[1])
        est["first_set_final_drive"] = fd1
    else:
        finals = (fd,) * len(ratios)
    overall = tuple(g * f for g, f in zip(ratios, finals, strict=True))
    if any(b >= a for a, b in itertools.pairwise(overall)):
        raise _RowError(col_gb, val["gear_ratios"],
                        "the overall ratios (with the estimated first-set final "
                        "drive) must strictly decrease")
    if val["rpm_at_120"] is not None:
        est["top_final_drive_from_rpm_at_120"] = implied_top_final_drive(
            val["rpm_at_120"], ratios[-1], val["wheel_radius"])
    kind = classify_automatic(sets, declared) if tr == "automatic" else None
    if val["turbo"] is None:
        turbo = rules.is_turbocharged(fuel, val["max_torque_speed"],
                                      val["max_power_speed"])
        est["turbo_by_rule"] = turbo
    else:
        t = val["turbo"].lower()
        if t not in TURBO:
            raise _RowError(COLUMNS["turbo"][0], val["turbo"],
                            f"must be one of {tuple(TURBO)}")
        turbo = TURBO[t]
    if val[rules.mass_column] is not None:
        base = val[rules.mass_column]
    else:
        base = val["empty_mass"] + 75.0
        est["mass_from_empty_plus_75_kg"] = COLUMNS[rules.mass_column][0]
    limited_flag = (val["speed_limited"] or "").strip().lower() in (
        "yes", "true", "1", "limited")
    limited = limited_flag or any(
        abs(val["top_speed"] / KPH - v) < 0.5 for v in rules.speed_limit_kph)
    ident = val["id"] or f"row {row}"
    name = f"{ident} {val['segment'] or ''} {_body(val['body'])} {fuel} " \
           f"{kind or tr}".replace("  ", " ")
    return FleetCar(
        row=row, id=ident, name=name, fuel=fuel, drive=drive, body=_body(val["body"]),
        transmission=tr, automatic_type=kind, max_power=val["max_power"],
        max_power_speed=val["max_power_speed"], max_torque=val["max_torque"],
        max_torque_speed=val["max_torque_speed"], gear_ratios=ratios,
        final_drives=finals, overall_ratios=overall, two_final_drives=len(sets) == 2,
        wheel_radius=val["wheel_radius"], empty_mass=val["empty_mass"],
        test_mass=base + rules.test_load, frontal_area=val["frontal_area"],
        height=val["height"], wheelbase=val["wheelbase"],
        time_0_100=val["time_0_100"], top_speed=val["top_speed"],
        speed_limited=limited, estimates=est, turbo=turbo)


#: largest number of data rows read from one table
MAX_ROWS = 100_000


def parse_fleet(text: str, source: str = "<table>", rules: FleetRules | None = None,
                ) -> FleetTable:
    """Parse a fleet table (CSV text) into :class:`FleetCar` records.

    Parameters
    ----------
    text : str
        The CSV text: one header row, then one car per row. Lines that start
        with ``#`` before the header are comments (title, source, licence).
    source : str, default '<table>'
        Name of the file, for messages.
    rules : FleetRules, optional
        Estimation rules (default :class:`FleetRules`).

    Returns
    -------
    FleetTable

    Raises
    ------
    InputFileError
        If the header lacks a required column or no row is usable.

    Warns
    -----
    RangeWarning
        One per skipped row: file, row, id, column, value as written, rule.
    """
    rules = rules or FleetRules()
    lines = text.splitlines(keepends=True)
    skip = 0
    while skip < len(lines) and lines[skip].lstrip().startswith("#"):
        skip += 1
    try:
        reader = csv.DictReader(io.StringIO("".join(lines[skip:])))
        header = reader.fieldnames
    except csv.Error as exc:
        raise InputFileError(f"{source}: malformed CSV header: {exc}") from None
    if not header:
        raise InputFileError(f"{source}: no header row")
    missing = [c for c, _, req in COLUMNS.values() if req and c not in header]
    if missing:
        raise InputFileError(f"{source}: missing column {missing[0]!r} "
                             f"(and {len(missing) - 1} more)" if len(missing) > 1
                             else f"{source}: missing column {missing[0]!r}")
    cars, skipped, n = [], [], 0
    try:
        for n, rec in enumerate(reader, start=1):
            if n > MAX_ROWS:
                raise InputFileError(f"{source}: more than {MAX_ROWS} rows")
            line = skip + 1 + reader.line_num - 1
            ident = (rec.get(COLUMNS["id"][0]) or "").strip() or "?"
            if None in rec:
                msg = (f"{source}: row {n} (line {line}, id {ident}): "
                       f"{len(rec[None])} more field(s) than the header: row skipped")
            else:
                try:
                    car = _car(rec, n, rules)
                    cars.append(car)
                    col = car.estimates.get("mass_from_empty_plus_75_kg")
                    if col:
                        warnings.warn(
                            f"{source}: row {n} (line {line}, id {ident}): {col!r} is "
                            "missing: the mass is the empty mass + 75 kg (driver)",
                            RangeWarning, stacklevel=2)
                    continue
                except _RowError as exc:
                    msg = (f"{source}: row {n} (line {line}, id {ident}): {exc.column}"
                           f" = {csv_cell(source, line, exc.column, exc.value)}: "
                           f"{exc.rule}: row skipped")
            skipped.append(msg)
            warnings.warn(msg, RangeWarning, stacklevel=2)
    except csv.Error as exc:
        raise InputFileError(f"{source}: malformed CSV at row {n + 1}: {exc}") from None
    if not cars:
        raise InputFileError(f"{source}: no usable row ({n} read, {len(skipped)} "
                             "skipped)")
    return FleetTable(source, tuple(cars), tuple(skipped), n)


def _field_names():
    return [f.name for f in fields(FleetCar)]


def overall_ratio_matrix(cars):
    """Overall ratios of `cars` as an (n_cars, max gears) array, NaN-padded."""
    g = max(c.gear_count for c in cars)
    out = np.full((len(cars), g), np.nan)
    for i, c in enumerate(cars):
        out[i, :c.gear_count] = c.overall_ratios
    return out
