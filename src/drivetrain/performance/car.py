r"""The batch engine's arrays: many designs, their forces and gear factors.

:func:`build_car` validates the inputs and broadcasts them to one row per
design (:class:`DesignArrays`); the helpers here give the forces of a gear at
full throttle -- engine tractive force (Eq. (4.8)), adhesion limit with load
transfer (Eqs. (4.19)–(4.20), (4.27)) and net force -- in the general form
and, for a quadratic torque curve, as the coefficients of the closed form.
The torque curve is probed here to detect that case (:func:`_quadratic_fit`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from drivetrain import axle_loads
from drivetrain._validation import as_float_array, check_choice, one_value
from drivetrain.engine import PiecewiseCubic
from drivetrain.exceptions import ParameterError
from drivetrain.performance import _fast
from drivetrain.performance.equations import equivalent_mass, g


class DesignArrays(NamedTuple):
    """Many designs as arrays: the batch engine's representation (SI units).

    Built and validated by :func:`build_car`; one row per design, (N, 1)
    columns for per-design values and (N, G) arrays for per-gear values.
    """

    n: np.ndarray        #: (N, G) overall ratios [-]
    eta: np.ndarray      #: (N, G) driveline efficiency per gear [-]
    m: np.ndarray        #: (N, 1) vehicle mass [kg]
    r: np.ndarray        #: (N, 1) wheel radius [m]
    a0: np.ndarray       #: (N, 1) rolling + grade resistance [N]
    c: np.ndarray        #: (N, 1) aerodynamic coefficient [kg/m]
    f_adh: np.ndarray    #: (N, 1) adhesion limit at zero aerodynamic load [N]
    adh_args: tuple | None   #: arguments of max_tractive_force when speed-dependent
    m_lock: np.ndarray   #: (N, G) equivalent mass, clutch locked [kg]
    m_slip: np.ndarray   #: (N, 1) equivalent mass, clutch slipping in gear 1 [kg]
    m_coast: np.ndarray  #: (N, 1) equivalent mass while declutched [kg]
    torque: object       #: full-throttle torque curve torque(speed) [N·m]
    w_idle: np.ndarray   #: (N, 1) idle speed [rad/s]
    w_max: np.ndarray    #: (N, 1) maximum engine speed [rad/s]
    breaks: np.ndarray = np.zeros(0)   #: engine speeds of the curve's corners [rad/s]
    poly: tuple | None = None    #: (p2, p1, p0) of a quadratic full-throttle curve
    k_adh: np.ndarray | None = None   #: (N, 1) d(adhesion limit)/d(aerodynamic load)
    cf_bad: np.ndarray | None = None  #: (N, 1) designs the closed form does not fit
    pieces: object = None    #: the curve's PiecewiseCubic (tables), or None


def _per_design(x, name, n_designs):
    if isinstance(x, (float, int, np.floating, np.integer)) and math.isfinite(x):
        # the usual scalar (one value for all designs): no array round trip
        if n_designs == 1:
            return np.array(float(x)).reshape(1, 1)   # (cheaper than np.full)
        return np.full((n_designs, 1), float(x))
    a = as_float_array(x, name)
    if a.ndim == 0:
        return np.full((n_designs, 1), float(a))
    if a.size in (1, n_designs) and (a.ndim == 1 or a.shape == (a.size, 1)):
        out = np.empty((n_designs, 1))
        out[...] = a.reshape(-1, 1)
        return out
    raise ParameterError(
        f"{name} must be a scalar or have one value per design ({n_designs}), "
        f"got shape {a.shape}")


def _per_gear(x, name, shape):
    a = as_float_array(x, name)
    # a fresh array filled by broadcasting (the values of
    # np.broadcast_to(a, shape).copy(), without its set-up cost); no more
    # axes than `shape`, as np.broadcast_to requires
    out = np.empty(shape)
    try:
        if a.ndim > len(shape):
            raise ValueError
        out[...] = a
    except ValueError:
        raise ParameterError(
            f"{name} must broadcast against the overall ratios of shape {shape}, "
            f"got shape {a.shape}") from None
    return out


#: numpydoc of the parameters the batch functions share with :func:`build_car`
_COMMON_DOC = """
    overall_ratios : array_like
        Overall ratios (gearbox × final drive), shape (n_gears,) or
        (n_designs, n_gears), strictly decreasing along each row. [-]
    torque_curve : callable
        ``torque_curve(speed)``: full-throttle engine torque [N·m] at speed
        [rad/s], broadcasting over arrays.
    idle_speed : array_like
        Engine idle speed, scalar or one per design. [rad/s]
    max_speed : array_like
        Maximum engine speed, scalar or one per design. [rad/s]
    vehicle_mass : array_like
        Vehicle mass, scalar or one per design. [kg]
    wheel_radius : array_like
        Effective tyre rolling radius. [m]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped aerodynamic coefficient :math:`c` of :math:`F_A = c v^2`. [kg/m]
    adhesion_coefficient : array_like
        Peak tyre–road adhesion coefficient :math:`\\mu_p`. [-]
    front_weight_fraction : array_like
        Static front share of the weight :math:`b/l`. [-]
    cg_height_ratio : array_like
        CG height over wheelbase :math:`h/l`. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : array_like, default 0.5
        Front share of the drive torque for AWD. [-]
    aero_height_ratio : array_like or None, default None
        Height of the aerodynamic force over wheelbase :math:`h_A/l`; None for
        no aerodynamic pitching moment. [-]
    slope : array_like, default 0
        Road slope, positive uphill. [rad]
    driveline_efficiency : array_like, default 1
        Driveline efficiency, broadcasting against `overall_ratios`
        (per gear allowed). [-]
    engine_inertia : array_like, default 0
        Engine, flywheel and clutch-cover inertia. [kg·m²]
    gearbox_inertia : array_like, default 0
        Clutch plate and gearbox inertia referred to the gearbox input,
        broadcasting against `overall_ratios` (per gear allowed). [kg·m²]
    wheel_inertia : array_like, default 0
        Sum of the wheels' inertias. [kg·m²]
    torque_breakpoints : array_like, default ()
        Engine speeds where the torque curve has corners (table knots, a
        motor's base speed); each gear's integral is split there. [rad/s]
    torque_scale : array_like, default 1
        Factor on the full-load torque, scalar or one per design: engine
        variants (a tuned or derated version of the same curve) in one sweep. [-]"""


def build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
              wheel_radius, rolling_resistance_coefficient, aerodynamic_coefficient,
              adhesion_coefficient, front_weight_fraction, cg_height_ratio,
              drive="fwd", front_torque_share=0.5, aero_height_ratio=None, slope=0.0,
              driveline_efficiency=1.0, engine_inertia=0.0, gearbox_inertia=0.0,
              wheel_inertia=0.0, torque_breakpoints=(), torque_scale=1.0,
              closed_form_rows=False):
    r"""
    Validated batch arrays of many designs: the batch engine's input.

    Every argument becomes an (n_designs, 1) or (n_designs, n_gears) array;
    the road load :math:`F_R = a_0 + c v^2` (Eq. (4.28)), the adhesion limit
    at zero aerodynamic load (Eqs. (4.19)–(4.20), (4.27)) and the equivalent
    masses (:func:`~drivetrain.performance.equivalent_mass`) are computed
    once. Where the torque curve is a quadratic without declared corners the
    closed-form coefficients are attached (``poly``, ``k_adh``), see the
    package docstring of :mod:`drivetrain.performance`.

    Parameters
    ----------{common}
    closed_form_rows : bool, default False
        Mark designs that fail a per-design closed-form check in ``cf_bad``
        (the batch engine runs them by quadrature) instead of sending all
        designs to the quadrature path.

    Returns
    -------
    car : DesignArrays
        The arrays of all designs (SI).

    Raises
    ------
    ParameterError
        On shapes that do not broadcast, ratios that do not strictly
        decrease, non-positive masses or radii, negative inertias or
        resistance coefficients, or an efficiency outside (0, 1].

    Examples
    --------
    >>> car = build_car([[12.0, 8.0, 5.5]], lambda w: 150.0 - 1e-4 * w * w,
    ...                 100.0, 600.0, 1100.0, 0.3, 0.015, 0.35, 0.9, 0.58, 0.3)
    >>> car.n.shape, car.m.shape, car.poly is not None
    ((1, 3), (1, 1), True)
    """
    n = as_float_array(overall_ratios, "overall_ratios")
    if n.ndim == 1:
        n = n[None, :]
    if n.ndim != 2 or n.shape[1] < 1:
        raise ParameterError(
            f"overall_ratios must have shape (n_designs, n_gears), got {n.shape}")
    if (n <= 0).any():
        raise ParameterError("overall_ratios must be > 0")
    if n.shape[1] > 1 and (n[:, 1:] >= n[:, :-1]).any():   # np.diff(n) >= 0
        raise ParameterError(
            "overall_ratios must strictly decrease from first to top gear in every "
            "design")
    if not callable(torque_curve):
        raise ParameterError("torque_curve must be a callable torque_curve(speed)")
    check_choice(drive, "drive", ("fwd", "rwd", "awd"))
    nd = n.shape[0]
    m = _per_design(vehicle_mass, "vehicle_mass", nd)
    r = _per_design(wheel_radius, "wheel_radius", nd)
    f_r = _per_design(rolling_resistance_coefficient, "rolling_resistance_coefficient",
                      nd)
    c = _per_design(aerodynamic_coefficient, "aerodynamic_coefficient", nd)
    mu = _per_design(adhesion_coefficient, "adhesion_coefficient", nd)
    bl = _per_design(front_weight_fraction, "front_weight_fraction", nd)
    hl = _per_design(cg_height_ratio, "cg_height_ratio", nd)
    th = _per_design(slope, "slope", nd)
    w_idle = _per_design(idle_speed, "idle_speed", nd)
    w_max = _per_design(max_speed, "max_speed", nd)
    given = (vehicle_mass, wheel_radius, adhesion_coefficient, max_speed,
             aerodynamic_coefficient, rolling_resistance_coefficient, idle_speed, slope)
    # the rules on the numbers given where all are plain floats (one design:
    # no numpy reduction per rule), else on the arrays; the same rules
    plain = all(type(x) in (float, int) for x in given)
    _check_car(bool if plain else np.any,
               *(given if plain else (m, r, mu, w_max, c, f_r, w_idle, th)))
    eta = _per_gear(driveline_efficiency, "driveline_efficiency", n.shape)
    if ((eta <= 0) | (eta > 1)).any():
        raise ParameterError("driveline_efficiency must be in (0, 1]")
    scale = _per_design(torque_scale, "torque_scale", nd)
    if (torque_scale <= 0 if type(torque_scale) in (float, int) else (scale <= 0).any()):
        raise ParameterError("torque_scale must be > 0")
    # the tractive force is eta n T(w) / r everywhere in the engine: a torque
    # factor per design is carried with the efficiency (x 1.0 leaves it as is)
    k_scale = one_value(scale)
    if type(k_scale) is not float or k_scale != 1.0:
        eta = eta * k_scale
    i_e = _per_design(engine_inertia, "engine_inertia", nd)
    # (one value for every design and gear: kept as a float, see one_value)
    i_g = (float(as_float_array(gearbox_inertia, "gearbox_inertia"))
           if type(gearbox_inertia) in (float, int)
           else _per_gear(gearbox_inertia, "gearbox_inertia", n.shape))
    i_w = _per_design(wheel_inertia, "wheel_inertia", nd)
    if (i_e < 0).any() or (i_g < 0 if type(i_g) is float else (i_g < 0).any()) or (
            i_w < 0).any():
        raise ParameterError("inertias must be >= 0")
    s = front_torque_share
    a0 = m * g * (f_r * np.cos(th) + np.sin(th))
    f_adh = np.asarray(axle_loads.max_tractive_force(
        m, mu, bl, hl, f_r, drive, s, th, 0.0, None), dtype=float).reshape(nd, 1)
    adh_args = None
    if aero_height_ratio is not None:
        hal = _per_design(aero_height_ratio, "aero_height_ratio", nd)
        adh_args = (m, mu, bl, hl, f_r, drive, s, th, hal)
        f_adh = np.asarray(axle_loads.max_tractive_force(
            m, mu, bl, hl, f_r, drive, s, th, 0.0, hal), dtype=float).reshape(nd, 1)
    # (per-design values shared by all designs as floats: see one_value)
    m_1, r_1, i_w1 = one_value(m), one_value(r), one_value(i_w)
    m_lock = np.asarray(equivalent_mass(m_1, r_1, n, one_value(i_e) + i_g, i_w1))
    m_slip = np.asarray(equivalent_mass(m_1, r_1, n[:, :1],
                                        i_g if type(i_g) is float else i_g[:, :1], i_w1))
    m_coast = np.asarray(equivalent_mass(m, r, 0.0, 0.0, i_w)).reshape(nd, 1)
    breaks = as_float_array(torque_breakpoints, "torque_breakpoints").ravel()
    pieces = _pieces_of(torque_curve)
    if pieces is not None:
        # the knots of a tabulated curve are its corners, declared or not
        torque_curve = pieces
        breaks = np.concatenate([breaks, pieces.breaks])
    if breaks.size:
        breaks = np.unique(breaks[(breaks > _lowest(w_idle)) & (breaks < _highest(w_max))])
    car = DesignArrays(n, eta, m, r, a0, c, f_adh, adh_args, m_lock, m_slip, m_coast,
                       torque_curve, w_idle, w_max, breaks, pieces=pieces)
    return _closed_form_car(car, closed_form_rows)


build_car.__doc__ = build_car.__doc__.replace("{common}", _COMMON_DOC)


def _check_car(anywhere, m, r, mu, w_max, c, f_r, w_idle, th):
    """The range rules of :func:`build_car` on the vehicle's values (floats or
    arrays; `anywhere` reduces a rule's outcome: ``bool`` or ``np.any``)."""
    for x, name in ((m, "vehicle_mass"), (r, "wheel_radius"), (mu,
                    "adhesion_coefficient"), (w_max, "max_speed")):
        if anywhere(x <= 0):
            raise ParameterError(f"{name} must be > 0")
    if anywhere(c < 0) or anywhere(f_r < 0):
        raise ParameterError(
            "aerodynamic_coefficient and rolling_resistance_coefficient must be >= 0")
    if anywhere(w_idle < 0) or anywhere(w_max <= w_idle):
        raise ParameterError("need 0 <= idle_speed < max_speed")
    if anywhere(abs(th) >= np.pi / 2):
        raise ParameterError("slope must lie in (-pi/2, pi/2)")


def _lowest(a):
    """The smallest value of array `a` as a float (one value: read, not reduced)."""
    return a.item() if a.size == 1 else float(a.min())


def _highest(a):
    """The largest value of array `a` as a float (one value: read, not reduced)."""
    return a.item() if a.size == 1 else float(a.max())


def _pieces_of(curve):
    """The :class:`~drivetrain.engine.PiecewiseCubic` behind `curve` (itself,
    or the ``torque`` method of a source whose ``full_load_curve`` is one),
    else None."""
    if isinstance(curve, PiecewiseCubic):
        return curve
    owner = getattr(curve, "__self__", None)
    if getattr(curve, "__name__", None) == "torque" and owner is not None:
        inner = getattr(owner, "full_load_curve", None)
        if isinstance(inner, PiecewiseCubic):
            return inner
    return None


def _adhesion(car, v):
    """Adhesion-limited tractive force; `v` has trailing axes (design, column)."""
    if car.adh_args is None:
        return car.f_adh
    m, mu, bl, hl, f_r, drive, s, th, hal = car.adh_args
    return axle_loads.max_tractive_force(m, mu, bl, hl, f_r, drive, s, th,
                                         car.c * v * v, hal)


class _Gear(NamedTuple):
    """Per-(design, segment) factors: engine speed per vehicle speed `ws`
    [1/m], tractive force per engine torque `kf` [1/m], equivalent mass and
    the engine speed held by a slipping clutch (None when locked)."""

    ws: np.ndarray
    kf: np.ndarray
    mass: np.ndarray
    w_fixed: np.ndarray | None = None

    def take(self, k):
        """Gear ``k[i]`` of each design i, as (N, 1) columns."""
        wf = None if self.w_fixed is None else _gather(self.w_fixed, k)
        return _Gear(_gather(self.ws, k), _gather(self.kf, k), _gather(self.mass, k),
                     wf)

    def rows(self, idx):
        """The designs (rows) `idx` only."""
        return _Gear(self.ws[idx], self.kf[idx], self.mass[idx],
                     None if self.w_fixed is None else self.w_fixed[idx])

    def columns(self, idx):
        """The columns `idx` only."""
        return _Gear(self.ws[:, idx], self.kf[:, idx], self.mass[:, idx],
                     None if self.w_fixed is None else self.w_fixed[:, idx])

    def entries(self, ri, ci):
        """Entries (ri[j], ci[j]) of a locked gear as (M, 1) columns."""
        return _Gear(*(a[ri, ci][:, None] for a in self[:3]))


def _gear_factors(car, n, eta, mass, w_fixed=None):
    """:class:`_Gear` of overall ratios `n` with efficiencies `eta`."""
    r = one_value(car.r)
    kf = eta * n
    kf /= r
    return _Gear(n / r, kf, mass, w_fixed)


def _engine_force(car, v, gear):
    """Full-throttle engine tractive force (no adhesion cap), Eq. (4.8)."""
    w = v * gear.ws if gear.w_fixed is None else gear.w_fixed
    if car.poly is not None:
        p2, p1, p0 = car.poly
        return ((p2 * w + p1) * w + p0) * gear.kf
    fast = _fast.torque(car, w)
    if fast is not None:
        return fast * gear.kf
    return np.asarray(car.torque(w), dtype=float) * gear.kf


def _grip(car, v, gear):
    """Adhesion limit as an equivalent engine force of `gear`.

    Without wheel slip the rotating parts take (m_eff - m) a of the engine
    force and the tyres pass the rest, F_x = F_e - (m_eff - m) a <= F_grip,
    so a = min((F_e - R)/m_eff, (F_grip - R)/m). Written as
    min(F_e, R + (F_grip - R) m_eff/m) - R over m_eff, the grip branch
    becomes this force, and the engine's integrals (m_eff / net force) apply
    to both branches unchanged."""
    res = car.a0 + car.c * (v * v)
    return res + (_adhesion(car, v) - res) * (gear.mass / car.m)


def _net_force(car, v, gear):
    """m_eff times the acceleration at full throttle (engine or grip branch)."""
    return _drive_forces(car, v, gear)[2]


def _drive_forces(car, v, gear):
    """Engine force, grip limit (:func:`_grip`) and net force (:func:`_net_force`)
    at `v`, each evaluated once."""
    f, cap = _engine_force(car, v, gear), _grip(car, v, gear)
    return f, cap, np.minimum(f, cap) - car.a0 - car.c * (v * v)


def _cf_engine_coefficients(car, gear):
    """Net force A v² + B v + C on the engine branch of `gear`."""
    p2, p1, p0 = car.poly
    if gear.w_fixed is None:
        ws, kf = gear.ws, gear.kf
        return kf * p2 * ws * ws - car.c, kf * p1 * ws, kf * p0 - car.a0
    w = gear.w_fixed
    return -car.c, 0.0, ((p2 * w + p1) * w + p0) * gear.kf - car.a0


def _cf_grip_coefficients(car, mass):
    """Grip branch A v² + C of the net force, in the engine branch's terms.

    The acceleration on the grip branch is (F_grip - R)/m (the tyres do not
    carry the rotating parts' inertia force), so in m_eff dv/dt = Q(v) the
    branch is (F_grip - R) m_eff/m (see :func:`_grip`)."""
    s = mass / car.m
    return (car.k_adh - 1.0) * car.c * s, (car.f_adh - car.a0) * s


def _cf_net_force(v, ae, be, ce, aa, ca):
    """Closed-form net force min(ae v² + be v + ce, aa v² + ca) (engine and
    grip branch, see :func:`_cf_engine_coefficients`) [N]."""
    return np.minimum((ae * v + be) * v + ce, aa * v * v + ca)


def _gather(a, k):
    """a[i, k[i]] for an index per row, as an (N, 1) array; (N, 1) arrays and
    scalars pass through."""
    a = np.asarray(a)
    if a.ndim < 2 or a.shape[1] == 1:
        return a
    k = np.asarray(k).reshape(-1)
    if k.size == 1:                      # one index for every row
        return a[:, k]
    # plain fancy indexing (take_along_axis costs ~8 µs of checks per call)
    return a[np.arange(a.shape[0]), k][:, None]


def _rows(car, idx):
    """The designs `idx` of `car` only (`car` itself where `idx` is its one
    design: the same values)."""
    if car.n.shape[0] == 1:
        i = np.asarray(idx)
        if i.shape == (1,) and i.dtype.kind in "iu" and i[0] == 0:
            return car

    def take(a):
        return a[idx] if isinstance(a, np.ndarray) and a.ndim == 2 else a

    adh = None if car.adh_args is None else tuple(take(a) for a in car.adh_args)
    return car._replace(**{f: take(getattr(car, f)) for f in car._fields
                           if f not in ("adh_args", "torque", "breaks", "pieces")},
                        adh_args=adh)


#: probe points (fractions of the engine speed range) of the quadratic test
_PROBE = np.array([0.0, 0.07, 0.19, 0.33, 0.5, 0.61, 0.74, 0.86, 0.95, 1.0])


#: results of :func:`_quadratic_fit` for the torque methods of frozen components
#: (which cannot change), by method and speed range: enough entries for a
#: sweep over many vehicles (each run probes its engine more than once;
#: 32 entries were cleared over and over by a loop over 200 cars), emptied
#: when full
_FITS: dict = {}
_FITS_SIZE = 1024


def _quadratic_fit(torque, lo, hi):
    """(p2, p1, p0) if ``torque`` is a polynomial of degree <= 2 on [lo, hi],
    else None (checked on ten points to 1e-10 of the largest torque).

    The probe depends only on the curve: for the method of a frozen
    component (an :class:`~drivetrain.components.Engine`'s ``torque``) it is
    kept (the key holds the component, whose curve is fixed)."""
    owner = getattr(torque, "__self__", None)
    params = getattr(owner, "__dataclass_params__", None)
    if params is None or not params.frozen:
        return _probe_quadratic(torque, lo, hi)
    key = (torque, lo, hi)
    fit = _FITS.get(key, _FITS)         # (_FITS itself: not kept yet)
    if fit is _FITS:
        if len(_FITS) >= _FITS_SIZE:
            _FITS.clear()
        fit = _FITS[key] = _probe_quadratic(torque, lo, hi)
    return fit


def _probe_quadratic(torque, lo, hi):
    """The probe of :func:`_quadratic_fit`."""
    if not hi > lo:
        return None
    w = lo + (hi - lo) * _PROBE
    try:
        with np.errstate(all="ignore"):
            t = np.asarray(torque(w), dtype=float)
    except Exception:       # the caller's own evaluation reports the problem
        return None
    if t.shape != w.shape or not np.all(np.isfinite(t)):
        return None
    # the quadratic through the first, middle and last probe (divided
    # differences), then checked on all of them
    w0, w1, w2 = w[0], w[4], w[-1]
    t0, t1, t2 = t[0], t[4], t[-1]
    s01 = (t1 - t0) / (w1 - w0)
    p2 = ((t2 - t1) / (w2 - w1) - s01) / (w2 - w0)
    p1 = s01 - p2 * (w0 + w1)
    p0 = t0 - (p2 * w0 + p1) * w0
    fit = (p2 * w + p1) * w + p0
    if np.max(np.abs(fit - t)) > 1e-10 * max(np.max(np.abs(t)), 1e-300):
        return None
    return float(p2), float(p1), float(p0)


def _closed_form_car(car, rows=False):
    """`car` with the coefficients of the closed form where it applies.

    It applies when the torque curve is a quadratic without corners, the
    adhesion limit is linear in the aerodynamic load (checked at several
    loads: an AWD limit can switch axles) and no gear's net-force quadratic
    is so nearly linear (A v << B) that the distance formula would lose more
    than seven digits; otherwise the quadrature path is kept. With `rows`,
    designs that fail a per-design check are marked in ``cf_bad`` (the batch
    engine runs them by quadrature) instead of sending all to quadrature."""
    if car.breaks.size:
        return car
    poly = _quadratic_fit(car.torque, _lowest(car.w_idle), _highest(car.w_max))
    if poly is None or not math.isfinite(_highest(np.abs(car.f_adh))):
        return car
    nd = car.n.shape[0]
    k = np.zeros((nd, 1))
    bad = None          # (N, 1) designs that fail a check, None: all pass
    if car.adh_args is not None:
        v_hi = car.w_max * car.r / car.n[:, -1:]
        f_1 = car.c * v_hi * v_hi
        cap_1 = np.asarray(_adhesion(car, v_hi), dtype=float).reshape(nd, 1)
        with np.errstate(all="ignore"):
            k = np.where(f_1 > 0, (cap_1 - car.f_adh) / f_1, 0.0)
            ok = np.isfinite(k) & np.isfinite(cap_1)
            for frac in (0.05, 0.25, 0.6, 0.9):
                cap = np.asarray(_adhesion(car, np.sqrt(frac) * v_hi),
                                 dtype=float).reshape(nd, 1)
                ok &= np.abs(car.f_adh + frac * k * f_1 - cap) <= 1e-10 * np.abs(cap_1)
        bad = ~ok
        k = np.where(ok, k, 0.0)
    p2, p1, _ = poly
    ws_max = _highest(car.n) / _lowest(car.r)
    if not (p2 <= 0 and _lowest(car.c) * _lowest(car.w_max) / ws_max
            >= 1e-7 * abs(p1) * ws_max * ws_max):
        # no quick bound: check every gear
        ws = car.n / car.r
        a = car.eta * ws * ws * ws * p2 - car.c
        b = car.eta * ws * ws * p1
        v_max = car.w_max / ws
        flat = np.any((b != 0) & (np.abs(a) * v_max < 1e-7 * np.abs(b)), axis=1,
                      keepdims=True)
        bad = flat if bad is None else bad | flat
    if bad is None or not bad.any():
        return car._replace(poly=poly, k_adh=k, cf_bad=None)
    if bad.all() or not rows:
        return car
    return car._replace(poly=poly, k_adh=k, cf_bad=bad)
