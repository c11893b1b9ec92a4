r"""Shift schedule component of an automatic (Fig. 4.85 of the chapter).

:class:`ShiftSchedule` holds the up- and downshift lines of every gear pair
(vehicle speed over throttle), the kick-down throttle and the converter
lock-up lines, checks them once (:func:`drivetrain.shifting.schedule.check_schedule`)
and delegates the decisions to :mod:`drivetrain.shifting.schedule`.
:meth:`ShiftSchedule.generate` builds one from a powertrain by the rule the
user picks (full throttle: crossing of successive tractive-force curves, given
as a callable ``F(gear, v)`` — e.g. through a torque converter — or, by
default, the rigid coupling's engine curves; part throttle: an engine-speed
line rising with throttle, or the economy lines of a fuel map, rule
``part_throttle_rule='economy'``:
:func:`drivetrain.shifting.schedule.economy_upshift_speeds` with the fuel
rate of each gear at the same wheel power, through the torque converter's
operating point where the lock-up lines leave it open).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivetrain.exceptions import ParameterError
from drivetrain.shifting import schedule as _sch
from drivetrain.shifting.rules import ShiftContext

__all__ = ["DEFAULT_KICKDOWN_THROTTLE", "ShiftSchedule", "economy_fuel_model"]

#: throttle above which the full-load downshift lines apply (kick-down switch
#: at the end of the pedal travel)
DEFAULT_KICKDOWN_THROTTLE = 0.95


def _lines(value, name):
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a table of numbers", name, value) from None
    return tuple(tuple(float(x) for x in row) for row in np.atleast_2d(arr))


@dataclass(frozen=True)
class ShiftSchedule:
    """Up/downshift lines, kick-down and converter lock-up of an automatic.

    Parameters
    ----------
    throttle : tuple of float
        Throttle breakpoints, strictly increasing from 0 to 1. [-]
    upshift : tuple of tuple of float
        Upshift line of each pair 1-2, 2-3, …: speed at each breakpoint. [m/s]
    downshift : tuple of tuple of float
        Downshift line of each pair 2-1, 3-2, …. [m/s]
    lockup, unlock : tuple of tuple of float, optional
        Lock-up and unlock lines of each gear (inf: never locks). [m/s]
    kickdown_throttle : float or None, default 0.95
        Throttle from which kick-down applies; None disables it. [-]
    name : str
        Label.

    Examples
    --------
    >>> s = ShiftSchedule((0.0, 1.0), ((5.0, 15.0),), ((3.0, 10.0),))
    >>> s.number_of_gears, s.next_gear(1, 11.0, 0.5).item()
    (2, 2)
    """

    throttle: tuple
    upshift: tuple
    downshift: tuple
    lockup: tuple | None = None
    unlock: tuple | None = None
    kickdown_throttle: float | None = DEFAULT_KICKDOWN_THROTTLE
    name: str = ""

    def __post_init__(self):
        object.__setattr__(self, "throttle", _lines(self.throttle, "throttle")[0])
        for name in ("upshift", "downshift"):
            object.__setattr__(self, name, _lines(getattr(self, name), name))
        g = len(self.upshift) + 1
        if (self.lockup is None) != (self.unlock is None):
            raise ParameterError("lockup and unlock lines go together", "lockup",
                                 None, "give both or neither")
        if self.lockup is None:
            inf = tuple(tuple(np.inf for _ in self.throttle) for _ in range(g))
            object.__setattr__(self, "lockup", inf)
            object.__setattr__(self, "unlock", inf)
        else:
            object.__setattr__(self, "lockup", _lines(self.lockup, "lockup"))
            object.__setattr__(self, "unlock", _lines(self.unlock, "unlock"))
        _sch.check_schedule(self.throttle, self.upshift, self.downshift,
                            self.lockup, self.unlock)
        k = self.kickdown_throttle
        if k is not None:
            if isinstance(k, bool) or not 0.0 < float(k) <= 1.0:
                raise ParameterError(
                    f"kickdown_throttle must be in (0, 1], got {k!r}",
                    "kickdown_throttle", k, "must be in (0, 1]")
            object.__setattr__(self, "kickdown_throttle", float(k))

    @property
    def number_of_gears(self) -> int:
        """Number of forward gears the schedule serves."""
        return len(self.upshift) + 1

    def arrays(self) -> dict:
        """The lines as arrays: throttle (K,), up/down (G-1, K), lock/unlock (G, K)."""
        return {"throttle": np.array(self.throttle), "upshift": np.array(self.upshift),
                "downshift": np.array(self.downshift), "lockup": np.array(self.lockup),
                "unlock": np.array(self.unlock)}

    def next_gear(self, gear, speed, throttle):
        """Gear after one decision, Fig. 4.85.

        See :func:`drivetrain.shifting.schedule.next_gear`.
        """
        a = self.arrays()
        return _sch.next_gear(gear, speed, throttle, a["throttle"], a["upshift"],
                              a["downshift"], self.kickdown_throttle)

    def full_throttle_upshift_speeds(self) -> np.ndarray:
        """Upshift speed of each pair on the full-throttle line (throttle 1). [m/s]"""
        a = self.arrays()
        return np.array([_sch.line_speed(a["throttle"], a["upshift"][i], 1.0)
                         for i in range(self.number_of_gears - 1)], dtype=float)

    def full_throttle_lockup_speeds(self) -> np.ndarray:
        """Lock-up speed of each gear at full throttle (inf: never). [m/s]"""
        a = self.arrays()
        return np.array([_sch.line_speed(a["throttle"], line, 1.0)
                         if np.all(np.isfinite(line)) else np.inf
                         for line in a["lockup"]], dtype=float)

    def __call__(self, ctx):
        """The schedule as a full-load shift rule (``ShiftLogic(rule=schedule)``):
        the upshift engine speeds of its full-throttle line, ``n_i v_i / r``,
        over the designs of a :class:`~drivetrain.shifting.rules.ShiftContext`."""
        n = np.asarray(ctx.overall_ratios, dtype=float)
        if n.shape[1] != self.number_of_gears:
            raise ParameterError(
                f"the shift schedule has {self.number_of_gears} gears, the gearbox "
                f"{n.shape[1]}", "schedule", self.name or "schedule",
                f"needs {n.shape[1]} gears")
        v = self.full_throttle_upshift_speeds()[None, :]
        return n[:, :-1] * v / np.asarray(ctx.wheel_radius, dtype=float)

    def locked(self, locked, gear, speed, throttle):
        """Lock-up clutch state after one decision.

        See :func:`drivetrain.shifting.schedule.lockup_state`.
        """
        a = self.arrays()
        return _sch.lockup_state(locked, gear, speed, throttle, a["throttle"],
                                 a["lockup"], a["unlock"])

    def check_powertrain(self, powertrain, vehicle) -> None:
        """Check the lines against the gears and engine speed range of a powertrain.

        Raises
        ------
        ParameterError
            If the gear counts differ or a line leaves the engine speed range.
        """
        if powertrain.number_of_gears != self.number_of_gears:
            raise ParameterError(
                f"the schedule has {self.number_of_gears} gears but the gearbox "
                f"{powertrain.number_of_gears}", "gears", self.number_of_gears,
                f"must be {powertrain.number_of_gears}")
        a = self.arrays()
        src = powertrain.source
        _sch.check_schedule(a["throttle"], a["upshift"], a["downshift"],
                            overall_ratios=powertrain.overall_ratios,
                            wheel_radius=vehicle.wheel_radius,
                            idle_speed=src.idle_speed, max_speed=src.max_speed)

    def to_dict(self) -> dict:
        """JSON-ready dict (speeds in m/s; a gear that never locks has None)."""
        def clean(rows):
            return [[x if np.isfinite(x) else None for x in row] for row in rows]
        return {"name": self.name, "throttle": list(self.throttle),
                "upshift_m_per_s": clean(self.upshift),
                "downshift_m_per_s": clean(self.downshift),
                "lockup_m_per_s": clean(self.lockup), "unlock_m_per_s": clean(self.unlock),
                "kickdown_throttle": self.kickdown_throttle}

    @classmethod
    def generate(cls, powertrain, vehicle, tractive_force=None, part_load_speed=None,
                 hysteresis=0.25, throttle=(0.0, 0.25, 0.5, 0.75, 1.0),
                 lockup_from_gear=None, lockup_engine_speed=None,
                 lockup_hysteresis=0.1, kickdown_throttle=DEFAULT_KICKDOWN_THROTTLE,
                 name="generated", part_throttle_rule="engine_speed", fuel=None):
        """A schedule generated from the powertrain's traction curves.

        Parameters
        ----------
        powertrain : Powertrain
            Engine and gearbox.
        vehicle : Vehicle
            Wheel radius and driveline efficiency.
        tractive_force : callable or tuple, optional
            Full-throttle curves ``F(gear, v)`` [N] (1-based gear, v in m/s) or
            sampled ``(speeds, forces)``; default the rigid coupling's, Eq. (4.8):
            :math:`F_i = \\eta_i n_i T_e(n_i v / r_w)/r_w` with the engine speed
            clipped to its range.
        part_load_speed, hysteresis, throttle : optional
            As for :func:`drivetrain.shifting.schedule.generate_schedule`.
        lockup_from_gear, lockup_engine_speed, lockup_hysteresis : optional
            As for :func:`drivetrain.shifting.schedule.generate_schedule`
            (speeds in rad/s).
        kickdown_throttle : float or None
            [-]
        name : str
            Label.
        part_throttle_rule : str, default 'engine_speed'
            A name of :data:`drivetrain.shifting.schedule.PART_THROTTLE_RULES`:
            'engine_speed' (an engine-speed line rising with throttle) or
            'economy' (upshift where the next gear burns less fuel for the
            same wheel power, :func:`economy_fuel_model`).
        fuel : FuelMap or WillansFuel, optional
            The engine's fuel model for 'economy' (required there), scaled to
            the engine by its maximum torque and speed
            (:meth:`~drivetrain.components.cycle.FuelMap.scaled_to`).
        """
        src = powertrain.source
        n = powertrain.overall_ratios
        r = vehicle.wheel_radius
        eta = powertrain.efficiencies(vehicle.driveline_efficiency)
        if tractive_force is None:
            ctx = ShiftContext.from_arrays(n, src.torque, src.idle_speed,
                                           src.max_speed, r, eta)

            def tractive_force(gear, v):
                v = np.asarray(v, dtype=float)
                f = ctx.tractive_force(v.reshape(-1), int(gear) - 1)
                return np.asarray(f).reshape(v.shape)
        limits = np.stack([src.idle_speed * r / n, src.max_speed * r / n], axis=1)
        rule = _sch.PART_THROTTLE_RULES.get(part_throttle_rule)
        fuel_rate = wheel_power = None
        if rule is _sch.PART_THROTTLE_RULES.get("economy"):
            if fuel is None:
                raise ParameterError(
                    "the economy part-throttle rule needs a fuel model (fuel=FuelMap)",
                    "fuel", None, "a FuelMap or WillansFuel")
            fuel_rate, wheel_power = economy_fuel_model(powertrain, vehicle, fuel)
        s = _sch.generate_schedule(tractive_force, limits, n, r, src.idle_speed,
                                   part_load_speed, hysteresis, throttle,
                                   lockup_from_gear, lockup_engine_speed,
                                   lockup_hysteresis, rule, fuel_rate, wheel_power)
        out = cls(tuple(s["throttle"]), s["upshift"], s["downshift"], s["lockup"],
                  s["unlock"], kickdown_throttle, name)
        out.check_powertrain(powertrain, vehicle)
        return out


def economy_fuel_model(powertrain, vehicle, fuel):
    r"""The two callables of the economy rule for a powertrain and fuel model.

    ``wheel_power(gear, v, throttle)``: :math:`P = \eta_g\,\theta\,
    T_{max}(\omega)\,\omega` with :math:`\omega = n_g v/r_w` held in
    [idle, max] (the throttle of the cycles' schedule gear choice: demanded
    over full-load power at the engine speed). ``fuel_rate(gear, v, power,
    throttle, locked)``: the gearbox input torque :math:`T_T = P/(\eta_g
    \omega_T)` at :math:`\omega_T = n_g v/r_w`; locked (or a rigid
    coupling) the engine runs at :math:`(\max(\omega_T, \omega_{idle}),
    T_T)`, open it runs at the converter's operating point for that turbine
    demand (:func:`drivetrain.cycles.automatic.turbine_match`); the fuel
    rate of `fuel` (scaled to the engine) there, +inf where the engine
    cannot give the torque or the speed.

    Parameters
    ----------
    powertrain : Powertrain
        Engine, gearbox and coupling (a torque converter or rigid).
    vehicle : Vehicle
        Wheel radius and driveline efficiency.
    fuel : FuelMap or WillansFuel
        Fuel model of the engine (or of a reference engine: scaled here).

    Returns
    -------
    fuel_rate, wheel_power : callable
    """
    from drivetrain.components.engine import Engine
    from drivetrain.cycles.automatic import turbine_match

    src = powertrain.source
    if not isinstance(src, Engine):
        raise ParameterError(
            f"the economy part-throttle rule needs an engine with a fuel map, got "
            f"{type(src).__name__}", "part_throttle_rule", "economy",
            "an Engine source")
    n = np.asarray(powertrain.overall_ratios, dtype=float)
    r = float(vehicle.wheel_radius)
    eta = powertrain.efficiencies(vehicle.driveline_efficiency)
    model = fuel.scaled_to(src.max_torque, src.max_speed)
    coupling = powertrain.coupling
    ch = (coupling.characteristic if getattr(coupling, "kind", "") == "torque_converter"
          else None)
    idle, top = float(src.idle_speed), float(src.max_speed)

    def wheel_power(gear, v, throttle):
        w = np.clip(n[gear - 1] * np.asarray(v, dtype=float) / r, idle, top)
        return eta[gear - 1] * np.asarray(throttle) * np.asarray(src.torque(w)) * w

    def fuel_rate(gear, v, power, throttle, locked):
        w_t = n[gear - 1] * np.asarray(v, dtype=float) / r
        w_t, p, locked = np.broadcast_arrays(w_t, np.asarray(power, dtype=float),
                                             np.asarray(locked, dtype=bool))
        with np.errstate(divide="ignore", invalid="ignore"):
            t_t = np.where(w_t > 0, p / (eta[gear - 1] * w_t), np.inf)
        w_e = np.maximum(w_t, idle)
        t_e = t_t.copy()
        open_ = ~locked & (ch is not None) & (t_t > 0) & np.isfinite(t_t)
        if np.any(open_):
            w_p, t_p, _, _ = turbine_match(ch, w_t[open_], t_t[open_], idle)
            w_e[open_], t_e[open_] = w_p, t_p
        t_max = np.asarray(src.torque(np.clip(w_e, idle, top)), dtype=float)
        ok = np.isfinite(t_e) & (t_e <= t_max * (1 + 1e-12)) & (w_e <= top * (1 + 1e-12))
        rate = np.asarray(model.fuel_rate(w_e, np.where(ok, t_e, 0.0)), dtype=float)
        return np.where(ok, rate, np.inf)

    return fuel_rate, wheel_power
