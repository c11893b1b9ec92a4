"""Torque-source components: combustion engine and electric motor."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from drivetrain import engine as _eng
from drivetrain import ratios as _ratios
from drivetrain._validation import as_float_array, check_positive
from drivetrain.exceptions import InfeasibleDesignError, ParameterError
from drivetrain.units import RPM


def _argmax(fun, lo, hi):
    """Speed of the maximum of `fun` on [lo, hi]: dense grid, then golden section.

    Plain numpy (no scipy.optimize import, which would cost ~0.4 s per CLI run).
    """
    w = np.linspace(lo, hi, 2001)
    y = np.asarray(fun(w))
    i = int(np.argmax(y))
    a, b = w[max(i - 1, 0)], w[min(i + 1, w.size - 1)]
    inv_phi = (np.sqrt(5.0) - 1.0) / 2.0
    c, d = b - inv_phi * (b - a), a + inv_phi * (b - a)
    fc, fd = float(fun(c)), float(fun(d))
    for _ in range(80):
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - inv_phi * (b - a)
            fc = float(fun(c))
        else:
            a, c, fc = c, d, fd
            d = a + inv_phi * (b - a)
            fd = float(fun(d))
    x = 0.5 * (a + b)
    return float(x) if float(fun(x)) >= y[i] else float(w[i])


class _PowerSource:
    """Shared behaviour of torque sources (full-load envelope in rad/s)."""

    def power(self, speed):
        """Full-load power at `speed` [rad/s]. [W]"""
        return _eng.engine_power(self.torque(speed), speed)

    @property
    def max_power(self) -> float:
        """Maximum full-load power. [W]"""
        return float(self.power(self.max_power_speed))

    def speed_at_power(self, power, branch="low"):
        """Speed [rad/s] at which the full-load power equals `power` [W].

        `branch` 'low' searches below the maximum-power speed (the overdrive
        side used by the power method of Eq. (4.35)), 'high' above it.
        Raises InfeasibleDesignError if the source cannot deliver `power`.
        """
        p_max = self.max_power
        if power > p_max * (1 + 1e-12):
            raise InfeasibleDesignError(
                f"the required power {power / 1e3:.2f} kW exceeds the maximum "
                f"power of the {self.kind} ({p_max / 1e3:.2f} kW at "
                f"{self.max_power_speed / RPM:.0f} rpm)"
            )
        wp = self.max_power_speed
        if power >= p_max:
            return wp
        if branch == "low":
            lo, hi = max(self.idle_speed, 1e-6), wp
        elif branch == "high":
            lo, hi = wp, self.max_speed
        else:
            raise ParameterError(f"branch must be 'low' or 'high', got {branch!r}")
        f_lo = float(self.power(lo)) - power
        f_hi = float(self.power(hi)) - power
        if f_lo * f_hi > 0:
            raise InfeasibleDesignError(
                f"the {self.kind} delivers {power / 1e3:.2f} kW nowhere on the "
                f"{branch} side of its maximum-power speed "
                f"({lo / RPM:.0f}–{hi / RPM:.0f} rpm)"
            )
        return _ratios.engine_speed_at_power(power, self.torque, lo, hi)


@dataclass(frozen=True)
class Engine(_PowerSource):
    """Combustion engine described by its full-throttle (WOT) torque curve.

    Build it with :meth:`from_polynomial_rpm` or :meth:`from_table`.

    Parameters
    ----------
    idle_speed : float
        Idle (lowest usable) speed. [rad/s]
    max_speed : float
        Maximum permitted speed. [rad/s]
    polynomial : tuple of float, optional
        SI polynomial coefficients, highest power first. [N·m/(rad/s)^k]
    table_speed, table_torque : tuple of float, optional
        Torque table [rad/s], [N·m] (PCHIP-interpolated, no overshoot).
    inertia : float, default 0
        Rotating inertia of engine and flywheel. [kg·m²]
    name : str
        A label.
    """

    idle_speed: float
    max_speed: float
    polynomial: tuple | None = None
    table_speed: tuple | None = None
    table_torque: tuple | None = None
    inertia: float = 0.0
    name: str = ""
    kind: str = field(default="engine", init=False, repr=False)
    _points: tuple = field(default=(), init=False, repr=False, compare=False)
    _table_curve: object = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self):
        check_positive(self.idle_speed, "idle_speed")
        check_positive(self.max_speed, "max_speed")
        if self.max_speed <= self.idle_speed:
            raise ParameterError(
                f"max_speed ({self.max_speed / RPM:.0f} rpm) must exceed idle_speed "
                f"({self.idle_speed / RPM:.0f} rpm)"
            )
        check_positive(self.inertia, "inertia", allow_zero=True)
        if (self.polynomial is None) == (self.table_speed is None):
            raise ParameterError("give either polynomial or table_speed/table_torque")
        if self.polynomial is not None:
            as_float_array(self.polynomial, "polynomial")
        else:
            if self.table_torque is None:
                raise ParameterError("table_torque is missing")
            check_positive(self.table_speed, "table_speed")
            curve = _eng.table_torque_curve(self.table_speed, self.table_torque)
            object.__setattr__(self, "_table_curve", curve)
        w = np.linspace(self.idle_speed, self.max_speed, 201)
        t = np.asarray(self.torque(w))
        if np.any(t <= 0):
            bad = w[int(np.argmax(t <= 0))]
            raise ParameterError(
                f"full-throttle torque must be > 0 between idle and max_speed, but it "
                f"is {float(self.torque(bad)):.3g} N·m at {bad / RPM:.0f} rpm"
            )
        lo, hi = self.idle_speed, self.max_speed
        w_t = _argmax(self.torque, lo, hi)
        w_p = _argmax(self.power, lo, hi)
        # (the maximum torque kept with its speed: a property read per study)
        object.__setattr__(self, "_points", (w_t, w_p, float(self.torque(w_t))))

    @classmethod
    def from_polynomial_rpm(
        cls, coefficients_rpm, idle_speed, max_speed, inertia=0.0, name=""
    ):
        """Engine from a torque polynomial in rpm (highest power first, as the book)."""
        c = _eng.polynomial_coefficients_from_rpm(
            as_float_array(coefficients_rpm, "torque polynomial")
        )
        return cls(
            idle_speed=idle_speed,
            max_speed=max_speed,
            polynomial=tuple(float(x) for x in c),
            inertia=inertia,
            name=name,
        )

    @classmethod
    def from_table(
        cls, speeds, torques, idle_speed=None, max_speed=None, inertia=0.0, name=""
    ):
        """Engine from a torque table (speeds [rad/s] strictly increasing, N·m)."""
        s = as_float_array(speeds, "torque table speeds")
        t = as_float_array(torques, "torque table torques")
        _eng.table_torque(s[:1], s, t)  # validates shape and order
        return cls(
            idle_speed=float(s[0]) if idle_speed is None else idle_speed,
            max_speed=float(s[-1]) if max_speed is None else max_speed,
            table_speed=tuple(s.tolist()),
            table_torque=tuple(t.tolist()),
            inertia=inertia,
            name=name,
        )

    @property
    def polynomial_rpm(self):
        """Torque polynomial for speed in rpm (highest power first), or None."""
        if self.polynomial is None:
            return None
        c = np.asarray(self.polynomial)
        return c * RPM ** np.arange(c.size - 1, -1, -1)

    @property
    def full_load_curve(self):
        """The full-throttle curve as a callable of speed [rad/s] -> N·m: the
        :class:`~drivetrain.engine.PiecewiseCubic` of a table (whose pieces the
        batch engine integrates directly), else :meth:`torque`."""
        return self.torque if self._table_curve is None else self._table_curve

    def torque(self, speed):
        """Full-throttle torque at `speed` [rad/s]. [N·m]"""
        if self.polynomial is not None:
            w = np.clip(np.asarray(speed, dtype=float), self.idle_speed, self.max_speed)
            return _eng.polynomial_torque(w, self.polynomial)
        return self._table_curve(speed)

    @property
    def torque_pieces(self):
        """:meth:`torque` as a :class:`~drivetrain.engine.PiecewiseCubic` (ends
        held), or None: the table's curve, or a polynomial of degree <= 3 as
        one piece over [idle, max] (its Taylor coefficients at idle), for
        kernels that read the pieces."""
        if self.polynomial is None:
            return self._table_curve
        p = np.asarray(self.polynomial, dtype=float)
        if p.size > 4:
            return None
        taylor = []
        for k in range(4):
            taylor.append(float(np.polyval(p, self.idle_speed)) / math.factorial(k)
                          if p.size else 0.0)
            p = np.polyder(p) if p.size > 1 else np.zeros(0)
        return _eng.PiecewiseCubic([self.idle_speed, self.max_speed],
                                   np.array(taylor[::-1])[:, None])

    def torque_slope(self, speed):
        """Slope of :meth:`torque`, dT/dω at `speed` [rad/s] (0 where the curve is
        held: outside [idle, max] for a polynomial, outside the table). [N·m/(rad/s)]"""
        if self.polynomial is not None:
            w = np.asarray(speed, dtype=float)
            s = _eng.polynomial_torque(w, np.polyder(np.asarray(self.polynomial)))
            return np.where((w >= self.idle_speed) & (w <= self.max_speed), s, 0.0)
        return self._table_curve.slope(speed)

    @property
    def max_torque_speed(self) -> float:
        """Speed of maximum torque. [rad/s]"""
        return self._points[0]

    @property
    def max_torque(self) -> float:
        """Maximum full-load torque. [N·m]"""
        return self._points[2]

    @property
    def max_power_speed(self) -> float:
        """Speed of maximum power. [rad/s]"""
        return self._points[1]


@dataclass(frozen=True)
class ElectricMotor(_PowerSource):
    """Electric motor: constant torque to base speed, then constant power.

    Parameters
    ----------
    max_torque : float
        Constant-torque level. [N·m]
    base_speed : float
        Base speed, end of constant torque. [rad/s]
    max_speed : float
        Maximum speed. [rad/s]
    inertia : float, default 0
        Rotor inertia. [kg·m²]
    name : str
        A label.
    """

    max_torque: float
    base_speed: float
    max_speed: float
    inertia: float = 0.0
    name: str = ""
    kind: str = field(default="motor", init=False, repr=False)

    def __post_init__(self):
        check_positive(self.max_torque, "max_torque")
        check_positive(self.base_speed, "base_speed")
        check_positive(self.max_speed, "max_speed")
        if self.max_speed < self.base_speed:
            raise ParameterError(
                f"max_speed ({self.max_speed:g} rad/s) must be >= base_speed "
                f"({self.base_speed:g} rad/s)"
            )
        check_positive(self.inertia, "inertia", allow_zero=True)

    @property
    def idle_speed(self) -> float:
        """A motor starts from standstill. [rad/s]"""
        return 0.0

    def torque(self, speed):
        """Torque envelope at `speed` [rad/s]. [N·m]"""
        w = np.clip(np.asarray(speed, dtype=float), 0.0, self.max_speed)
        return _eng.motor_torque(w, self.max_torque, self.base_speed, self.max_speed)

    @property
    def max_torque_speed(self) -> float:
        """Lowest speed of maximum torque (standstill). [rad/s]"""
        return 0.0

    @property
    def max_power_speed(self) -> float:
        """Highest speed of maximum power: the maximum speed. [rad/s]

        A motor holds its maximum power from base to maximum speed. Designing
        the top gear for the balance at the highest of these speeds (Eq. (4.36))
        gives the same top speed with the largest ratio, i.e. the most wheel
        torque below it (sec. 4.2: a single ratio that reaches the top speed at
        the motor's maximum speed).
        """
        return self.max_speed


@dataclass(frozen=True)
class ConstantTorque(_PowerSource):
    """A torque source that delivers the same torque at every speed.

    The stand-in engine of the chapter's clutch-engagement examples
    (Examples 4.5.3, 4.5.4 and 4.5.9: a constant 60 N·m "maintained" during
    the launch; Problem 4.14: 0 N·m, the engine dragged by the clutch).

    Parameters
    ----------
    torque : float
        Torque at every speed, >= 0. [N·m]
    inertia : float, default 0
        Rotating inertia of engine and flywheel. [kg·m²]
    idle_speed : float, default 0
        Lowest usable speed (0: none). [rad/s]
    max_speed : float, default inf
        Highest usable speed (inf: none). [rad/s]
    name : str
        A label.

    Examples
    --------
    >>> src = ConstantTorque(60.0, inertia=0.25)
    >>> float(src.torque(150.0)), src.max_torque, src.kind
    (60.0, 60.0, 'constant_torque')
    """

    torque_value: float
    inertia: float = 0.0
    idle_speed: float = 0.0
    max_speed: float = float("inf")
    name: str = ""
    kind: str = field(default="constant_torque", init=False, repr=False)

    def __post_init__(self):
        check_positive(self.torque_value, "torque", allow_zero=True)
        check_positive(self.inertia, "inertia", allow_zero=True)
        check_positive(self.idle_speed, "idle_speed", allow_zero=True)
        if not float(self.max_speed) > float(self.idle_speed):
            raise ParameterError(
                f"max_speed must exceed idle_speed ({self.idle_speed!r} rad/s), got "
                f"{self.max_speed!r}", "max_speed", self.max_speed,
                "must exceed idle_speed")
        for name in ("torque_value", "inertia", "idle_speed", "max_speed"):
            object.__setattr__(self, name, float(getattr(self, name)))

    def torque(self, speed):
        """The constant torque, broadcast to the shape of `speed` [rad/s]. [N·m]"""
        return self.torque_value + 0.0 * np.asarray(speed, dtype=float)

    @property
    def max_torque(self) -> float:
        """The constant torque. [N·m]"""
        return self.torque_value

    @property
    def max_torque_speed(self) -> float:
        """Lowest speed of maximum torque (the idle speed). [rad/s]"""
        return self.idle_speed

    @property
    def max_power_speed(self) -> float:
        """Speed of maximum power (the maximum speed). [rad/s]"""
        return self.max_speed
