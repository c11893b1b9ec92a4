r"""The estimation rules of a fleet table: :class:`FleetRules`.

What a table of real cars (:mod:`drivetrain.schemas.fleet`) does not give —
drag coefficient, rolling resistance, grip, inertias, shift times, the
converter and DCT rules, the full-load shape — estimated by one stated rule
each, the same for every car; :meth:`FleetRules.assumptions` states them and
:meth:`FleetRules.chosen_on_table` marks the constants picked on the bundled
table. Re-exported by :mod:`drivetrain.schemas.fleet`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from drivetrain.exceptions import ParameterError
from drivetrain.units import KPH, RPM

__all__ = ["ANCHORS", "AWD_SPLITS", "FleetRules"]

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
        Drag coefficient :math:`C_d` by body type (typical 2005–2015 values;
        older models: ``drag_era_year``). [-]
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
    fast_shift_power_to_mass : float or None, default 80
        The power-to-weight :math:`P_{max}/m` from which a manual car's
        published 0–100 km/h time is taken to come from a fast-shifting
        tester: its upshifts lose ``fast_shift_time`` instead of
        ``shift_times['manual']`` (:meth:`shift_time`). None: every manual
        car shifts in ``shift_times['manual']``. Chosen on the table (60,
        70, 80, 90, 100, 120 and 150 W/kg tried; 70–120 passed the two-fold
        check, 150 left one half unchanged, 60 failed). [W/kg]
    fast_shift_time : float, default 0.35
        Torque interruption of such a tester's manual upshift: the middle of
        the 0.3–0.4 s that road-test shifts take in the literature. [s]
    converter_open_gears : int, default 2
        Number of the lowest gears in which a converter automatic of at most
        ``converter_open_max_gears`` gears keeps its lock-up clutch open at
        full throttle (:meth:`gear_efficiency_factors`): past the launch (the
        coupling point) the converter runs in its coupling range, torque
        ratio 1, with the slip as a loss. 0: locked from the coupling point
        of first gear on. [-]
    converter_open_max_gears : int, default 6
        The largest gear count of the converter automatics with that rule:
        the 4- to 6-speed designs close the lock-up clutch at full throttle
        only from third gear; the 7- to 8-speed designs of the table's years
        (ZF 8HP, Mercedes 7G-Tronic, Aisin 8-speed) close it right after the
        launch. Chosen on the table (every converter automatic also passed
        the two-fold check, less well). [-]
    converter_slip_efficiency : float, default 0.92
        The converter's efficiency in the coupling range at full throttle,
        the speed ratio ν (torque ratio 1): 0.90–0.95 past the coupling
        point, the middle value; it multiplies the driveline efficiency of
        the open gears (the engine's speed rise by 1/ν is neglected). [-]
    dct_top_ratio : float or None, default 0.55
        A single decreasing ratio set is a DCT where its top gearbox ratio is
        below this value and it has at most ``dct_max_gears`` gears (a
        layshaft box with a separate final drive takes any overdrive: the
        table's single-set 7-speed DCTs end at 0.46 and 0.52; the overdrive
        of one planetary set of a 4- to 8-speed automatic lies at 0.6–0.75);
        :func:`classify_automatic`. None: only two ratio sets make a DCT.
        Chosen on the table. [-]
    dct_max_gears : int, default 7
        The 9-speed planetary automatics (ZF 9HP: 0.48) reach such overdrives
        too. [-]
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
    drag_era_year : float or None, default 2010
        The body-type drag coefficients are those of 2005–2015 designs (the
        middle year 2010); a model released before it gets
        :math:`C_d` × (1 + ``drag_era_rate`` × (2010 − year)) (the
        table's 'Release date'; :meth:`drag_coefficient`). None, or no
        release year: the body type's value. [year]
    drag_era_rate : float, default 0.01
        Relative fall of production cars' mean drag coefficient per year
        (from about 0.33–0.34 around 2000 to 0.30 around 2012, roughly 0.003
        a year: 1 % of the value); the base year and the rate were tried on
        the table (2010 and 2013, 0.5–2 %/year). [1/year]
    unmarked_limit_margin : float or None, default None
        A rule of the data, not physics, and off by default: a published top
        speed that is a multiple of ``unmarked_limit_step_kph`` and that the
        model's power-limited top speed exceeds by more than this fraction is
        taken as an electronic limit (or a limit to the tyres' speed rating)
        that the table does not mark, and is excluded from the top-speed
        score like the marked ones (:meth:`unmarked_limits`; the report
        lists them). It selects cars by the model's own error, so a score
        with it on is not a test of the model: the default scores every top
        speed but the marked and ``speed_limit_kph`` limits. 0.10 (about
        three times the model's top-speed MAPE) excludes 3 of the bundled
        cars (top-speed MAPE 3.16 -> 2.73 %). [-]
    unmarked_limit_step_kph : float, default 5
        The round numbers of that rule. [km/h]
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
    fast_shift_power_to_mass: float | None = 80.0
    fast_shift_time: float = 0.35
    converter_open_gears: int = 2
    converter_open_max_gears: int = 6
    converter_slip_efficiency: float = 0.92
    dct_top_ratio: float | None = 0.55
    dct_max_gears: int = 7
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
    drag_era_year: float | None = 2010.0
    drag_era_rate: float = 0.01
    unmarked_limit_margin: float | None = None
    unmarked_limit_step_kph: float = 5.0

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
            ("fast_shift_power_to_mass", self.fast_shift_power_to_mass, 0.0,
             math.inf, "None or >= 0 W/kg"),
            ("fast_shift_time", self.fast_shift_time, 0.0, 5.0, "in [0, 5] s"),
            ("converter_open_gears", self.converter_open_gears, 0, 20,
             "an integer in [0, 20]"),
            ("converter_open_max_gears", self.converter_open_max_gears, 1, 20,
             "an integer in [1, 20]"),
            ("converter_slip_efficiency", self.converter_slip_efficiency, 0.5, 1.0,
             "in [0.5, 1]"),
            ("dct_top_ratio", self.dct_top_ratio, 0.2, 2.0, "None or in [0.2, 2]"),
            ("dct_max_gears", self.dct_max_gears, 1, 20, "an integer in [1, 20]"),
            ("drag_era_year", self.drag_era_year, 1900.0, 2100.0,
             "None or in [1900, 2100]"),
            ("drag_era_rate", self.drag_era_rate, 0.0, 0.1, "in [0, 0.1] per year"),
            ("unmarked_limit_margin", self.unmarked_limit_margin, 0.0, 1.0,
             "None or in [0, 1]"),
            ("unmarked_limit_step_kph", self.unmarked_limit_step_kph, 1.0, 100.0,
             "in [1, 100] km/h"),
        )
        optional = ("converter_stall_speed_rpm", "fast_shift_power_to_mass",
                    "dct_top_ratio", "drag_era_year",
                    "unmarked_limit_margin")
        integers = ("converter_open_gears", "converter_open_max_gears", "dct_max_gears")
        for name, value, lo, hi, rule in checks:
            if value is None and name in optional:
                continue
            if name in integers and (isinstance(value, bool)
                                     or not isinstance(value, int)):
                raise ParameterError(f"{name} = {value!r}: must be {rule}",
                                     field=name, value=value, rule=rule)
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

    def shift_time(self, kind, max_power, test_mass):
        r"""Torque interruption of each upshift of a car, by the shift-time rule.

        A manual car whose power-to-weight :math:`P_{max}/m` reaches
        ``fast_shift_power_to_mass`` loses ``fast_shift_time`` per upshift
        (its published time comes from a tester shifting fast); the other
        manual cars, and every automatic, ``shift_times[kind]``.

        Parameters
        ----------
        kind : {'manual', 'converter', 'dct', 'cvt'}
            Transmission (``FleetCar.kind``). [-]
        max_power : float
            Peak engine power :math:`P_{max}`. [W]
        test_mass : float
            Test mass :math:`m`. [kg]

        Returns
        -------
        float
            Shift time. [s]

        Examples
        --------
        >>> r = FleetRules()
        >>> r.shift_time("manual", 60e3, 1200.0), r.shift_time("manual", 120e3, 1200.0)
        (0.5, 0.35)
        >>> r.shift_time("dct", 120e3, 1200.0)
        0.15
        """
        fast = self.fast_shift_power_to_mass
        if kind == "manual" and fast is not None and max_power / test_mass >= fast:
            return float(self.fast_shift_time)
        return float(self.shift_times[kind])

    def gear_efficiency_factors(self, kind, gear_count, columns=None):
        r"""Factor on the driveline efficiency of each gear of a car.

        A converter automatic of at most ``converter_open_max_gears`` gears
        keeps its lock-up clutch open in its ``converter_open_gears`` lowest
        gears at full throttle; past the launch (which ends at the coupling
        point) the converter then runs in its coupling range with torque
        ratio 1 and efficiency :math:`\eta_{TC} = \nu`
        (``converter_slip_efficiency``; the chapter's converter efficiency
        :math:`\eta = \nu\, k_T`, section 4.6.1). Every other gear and
        transmission: 1.

        Parameters
        ----------
        kind : {'manual', 'converter', 'dct', 'cvt'}
            Transmission (``FleetCar.kind``). [-]
        gear_count : int
            The car's number of gears. [-]
        columns : int, optional
            Length of the answer (default `gear_count`; padding gears get 1). [-]

        Returns
        -------
        ndarray
            One factor per gear. [-]

        Examples
        --------
        >>> FleetRules().gear_efficiency_factors("converter", 6)
        array([0.92, 0.92, 1.  , 1.  , 1.  , 1.  ])
        >>> float(FleetRules().gear_efficiency_factors("converter", 8).min())
        1.0
        """
        out = np.ones(gear_count if columns is None else columns)
        if kind == "converter" and gear_count <= self.converter_open_max_gears:
            out[:min(self.converter_open_gears, gear_count)] = \
                self.converter_slip_efficiency
        return out

    def drag_coefficient(self, body, year=None):
        r"""Drag coefficient of a car by its body type and release year.

        :math:`C_d` of ``drag_coefficients[body]`` (else 'other'), times
        :math:`1 + r\,\max(0, y_0 - y)` with :math:`y_0` =
        ``drag_era_year`` and :math:`r` = ``drag_era_rate``: designs older
        than the body-type values are less streamlined.

        Parameters
        ----------
        body : str
            Body type (``FleetCar.body``). [-]
        year : float, optional
            Release year (``FleetCar.release_year``); None: no era factor. [year]

        Returns
        -------
        float
            :math:`C_d`. [-]

        Examples
        --------
        >>> r = FleetRules()
        >>> r.drag_coefficient("sedan", 2014), round(r.drag_coefficient("sedan", 1994), 6)
        (0.29, 0.3364)
        """
        cd = self.drag_coefficients.get(body, self.drag_coefficients["other"])
        if self.drag_era_year is None or year is None:
            return float(cd)
        return float(cd * (1.0 + self.drag_era_rate * max(0.0, self.drag_era_year - year)))

    def unmarked_limits(self, published, predicted):
        r"""Which published top speeds the unmarked-limit rule excludes.

        A rule of the data: a published top speed that is a multiple of
        ``unmarked_limit_step_kph`` (within 0.5 km/h) and below the model's
        power-limited top speed by more than ``unmarked_limit_margin``
        (predicted > published × (1 + margin)).

        Parameters
        ----------
        published, predicted : array_like
            Published and predicted top speeds. [m/s]

        Returns
        -------
        ndarray of bool
            True: taken as a limit the table does not mark. [-]

        Examples
        --------
        >>> v = np.array([210.0, 213.0, 210.0]) * KPH
        >>> on = FleetRules(unmarked_limit_margin=0.10)
        >>> on.unmarked_limits(v, v * [1.12, 1.12, 1.05]).tolist()
        [True, False, False]
        >>> FleetRules().unmarked_limits(v, v * [1.12, 1.12, 1.05]).tolist()  # off
        [False, False, False]
        """
        pub = np.atleast_1d(np.asarray(published, dtype=float))
        pred = np.atleast_1d(np.asarray(predicted, dtype=float))
        if self.unmarked_limit_margin is None:
            return np.zeros(pub.shape, dtype=bool)
        kph = pub / KPH
        step = self.unmarked_limit_step_kph
        rem = np.abs(kph - step * np.round(kph / step))
        return (rem < 0.5) & (pred > pub * (1.0 + self.unmarked_limit_margin))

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
            f"manual shift time {st['manual']:g} s"
            + ("" if self.fast_shift_power_to_mass is None else
               f", {self.fast_shift_time:g} s from {self.fast_shift_power_to_mass:g} "
               "W/kg (the fast-shift threshold: 60–150 W/kg tried; 0.35 s is the "
               "middle of the literature's 0.3–0.4 s)"),
            f"engine speed limit {wmax['petrol']:g} (petrol) / {wmax['diesel']:g} "
            "(diesel) × ω(Pmax)",
            (f"converter stall speed {self.converter_stall_speed_over_power_speed:g}"
             " × ω(Pmax)" if self.converter_stall_speed_rpm is None else
             f"converter stall speed {self.converter_stall_speed_rpm:g} rpm (the "
             "middle of the typical 2000–2600 rpm; 2000–2600 rpm were tried on "
             "the table, 2000 scored best, the middle value was kept rather than "
             "the best one)"),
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
            *([] if self.converter_open_gears == 0 else [
                f"converter open in gears 1–{self.converter_open_gears} for "
                f"automatics of at most {self.converter_open_max_gears} gears (all "
                "converter automatics also tried; the slip efficiency "
                f"{self.converter_slip_efficiency:g} is the middle of 0.90–0.95)"]),
            *([] if self.dct_top_ratio is None else [
                f"DCT by a top gearbox ratio below {self.dct_top_ratio:g} "
                f"(at most {self.dct_max_gears} gears)"]),
            f"frontal area {self.area_fill:g} × width × height",
            *([] if self.drag_era_year is None else [
                f"drag coefficient +{100 * self.drag_era_rate:g} %/year before "
                f"{self.drag_era_year:g} (base years 2010 and 2013, rates 0.5–2 %/year "
                "tried)"]),
            *([] if self.unmarked_limit_margin is None else [
                "unmarked electronic limits: published top speeds that are a "
                f"multiple of {self.unmarked_limit_step_kph:g} km/h that the "
                "power-limited prediction exceeds by more than "
                f"{100 * self.unmarked_limit_margin:g} %, excluded from the "
                "top-speed score (a rule of the data; "
                "8, 10, 12 and 15 % and multiples of 10 km/h tried)"]),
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
            f"drag coefficient by body type: {cd}"
            + ("" if self.drag_era_year is None else
               f"; models released before {self.drag_era_year:g}: "
               f"× (1 + {self.drag_era_rate:g} × ({self.drag_era_year:g} − year)) "
               "(the table's release date; older designs less streamlined)"),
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
            + ", then power-on upshifts"
            + ("" if self.converter_open_gears == 0 else
               f"; automatics of at most {self.converter_open_max_gears} gears keep "
               f"the converter open (coupling range, efficiency "
               f"{self.converter_slip_efficiency:g}) in gears "
               f"1–{self.converter_open_gears}")
            + "; DCTs: clutch launch and short shifts; "
            "CVTs: the stepped stand-in (no CVT model in the batch yet)",
            f"rotating inertias: engine {a:g} + {b:g}·P[kW] kg·m², gearbox "
            f"{self.gearbox_inertia:g} kg·m², wheels 4 × {self.wheel_inertia:g}·"
            "(r/0.3 m)³ kg·m²",
            f"upshift torque interruption: {st}"
            + ("" if self.fast_shift_power_to_mass is None else
               f"; manual cars of power-to-weight ≥ {self.fast_shift_power_to_mass:g} "
               f"W/kg {self.fast_shift_time:g} s (published times of a tester "
               "shifting fast)")
            + f"; upshift rule '{self.shift_rule}' "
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
            "scored"
            + ("" if self.unmarked_limit_margin is None else
               "; a rule of the data, not physics: a published top speed that is a "
               f"multiple of {self.unmarked_limit_step_kph:g} km/h that the "
               "model's power-limited top speed exceeds by more than "
               f"{100 * self.unmarked_limit_margin:g} % is taken as a limit the "
               "table does not mark (an electronic limit, or one to the tyres' "
               "speed rating) and is not scored either"),
        ]
