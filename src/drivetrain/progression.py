r"""Intermediate gear ratios between the lowest and highest gear (4.3.3).

All functions take the lowest ratio :math:`n_1` and highest ratio :math:`n_N`
(overall or gearbox ratios alike), broadcast over arrays of them, and return
the ratios of all :math:`N` gears along a new last axis, so a sweep of designs
gives an array of shape ``(n_designs, N)``.

References
----------
.. [1] M. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Wiley, 2012, ch. 4, sec. 4.3.3 and Problems 4.7–4.9.
.. [2] H. Naunheimer et al., *Automotive Transmissions*, 2nd ed. Springer,
   2011, sec. 4.2.3 (geometric and progressive ratio series).
"""

from __future__ import annotations

import warnings

import numpy as np

from drivetrain._registry import Registry
from drivetrain._validation import check_positive
from drivetrain.exceptions import ParameterError, RangeWarning

__all__ = [
    "SPACINGS",
    "equal_dv_ratios",
    "geometric_ratios",
    "geometric_step",
    "linear_locus_ratios",
    "progressive_first_step",
    "progressive_ratios",
    "ratios_from_steps",
    "shift_speed_ratios",
    "spaced_ratios",
    "two_level_ratios",
]

#: Practical range of the progression factor k, Eq. (4.58).
PROGRESSIVE_K_RANGE = (0.8, 1.0)


def _check(lowest, highest, number_of_gears):
    if int(number_of_gears) != number_of_gears or number_of_gears < 2:
        raise ParameterError(
            f"number_of_gears must be an integer >= 2, got {number_of_gears!r}"
        )
    n1 = check_positive(lowest, "lowest")
    nn = check_positive(highest, "highest")
    if np.any(n1 <= nn):
        raise ParameterError(
            f"lowest gear ratio must exceed the highest, got lowest={lowest!r}, "
            f"highest={highest!r}"
        )
    return n1, nn, int(number_of_gears)


def ratios_from_steps(lowest, steps):
    r"""
    Gear ratios from the first ratio and the step ratios :math:`C_i = n_i/n_{i+1}`.

    :math:`n_{i+1} = n_1 / \prod_{j \le i} C_j`, Eq. (4.56).

    Parameters
    ----------
    lowest : array_like
        First-gear ratio :math:`n_1`. [-]
    steps : array_like
        Step ratios along the last axis, :math:`N-1` of them. [-]

    Returns
    -------
    ratios : ndarray
        The :math:`N` ratios along the last axis. [-]

    Examples
    --------
    >>> ratios_from_steps(8.0, [2.0, 2.0])
    array([8., 4., 2.])
    """
    c = np.asarray(steps, dtype=float)
    n1 = np.asarray(lowest, dtype=float)[..., None]
    cum = np.cumprod(c, axis=-1)
    ones = np.ones((*cum.shape[:-1], 1))
    return n1 / np.concatenate([ones, cum], axis=-1)


def geometric_step(lowest, highest, number_of_gears):
    r"""
    Geometric progression constant :math:`C_g`, Eq. (4.46).

    :math:`C_g = (n_1/n_N)^{1/(N-1)}`.

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N` (>= 2). [-]

    Returns
    -------
    step : float or ndarray
        :math:`C_g`. [-]

    Examples
    --------
    >>> geometric_step(16.0, 1.0, 5)
    2.0
    """
    n1, nn, n = _check(lowest, highest, number_of_gears)
    out = (n1 / nn) ** (1.0 / (n - 1))
    return out.item() if out.ndim == 0 else out


def geometric_ratios(lowest, highest, number_of_gears):
    r"""
    Geometric progression of gear ratios, Eqs. (4.39)–(4.47).

    Every upshift at the same engine speed :math:`\omega_H` lands at the same
    :math:`\omega_L` (Fig. 4.15), so all steps equal :math:`C_g` and
    :math:`n_i = n_1 / C_g^{\,i-1}` (4.47).

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N`. [-]

    Returns
    -------
    ratios : ndarray
        The :math:`N` ratios along the last axis, decreasing. [-]

    Examples
    --------
    >>> geometric_ratios(16.0, 1.0, 5)
    array([16.,  8.,  4.,  2.,  1.])
    """
    n1, nn, n = _check(lowest, highest, number_of_gears)
    i = np.arange(n)
    c = (n1 / nn)[..., None] ** (1.0 / (n - 1))
    out = n1[..., None] / c**i
    out[..., -1] = nn  # exact end point
    return out


def progressive_first_step(lowest, highest, number_of_gears, k):
    r"""
    First step ratio :math:`C_1` of a progressive design, Eqs. (4.53)–(4.55).

    With :math:`C_{i+1} = k C_i` (4.51) and :math:`\prod C_i = n_1/n_N`
    (4.52): :math:`C_1 = (n_1/n_N)^{1/(N-1)}\,k^{-(N-2)/2}` (4.54); for
    :math:`N = 5`, :math:`C_1 = (n_1/n_5)^{1/4} k^{-3/2}` (4.55).

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N`. [-]
    k : array_like
        Progression factor (1 = geometric, < 1 progressive). [-]

    Returns
    -------
    step : float or ndarray
        :math:`C_1`. [-]

    Examples
    --------
    >>> round(progressive_first_step(16.0, 1.0, 5, 1.0), 6)
    2.0
    """
    n1, nn, n = _check(lowest, highest, number_of_gears)
    kk = check_positive(k, "k")
    out = (n1 / nn) ** (1.0 / (n - 1)) * kk ** (-(n - 2) / 2.0)
    return out.item() if out.ndim == 0 else out


def progressive_ratios(lowest, highest, number_of_gears, k=0.9):
    r"""
    Progressive gear ratios with factor :math:`k`, Eqs. (4.48)–(4.58).

    Step ratios shrink by :math:`k` from gear to gear, :math:`C_{i+1} = kC_i`,
    so low gears get larger tractive-force differences and high gears closer
    speed ranges; :math:`k = 1` is the geometric progression. The practical
    range is :math:`0.8 \le k \le 1` (4.58): outside it a
    :class:`~drivetrain.exceptions.RangeWarning` is issued, since the top two
    gears crowd together (or the design becomes regressive).

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N`. [-]
    k : array_like, default 0.9
        Progression factor. [-]

    Returns
    -------
    ratios : ndarray
        The :math:`N` ratios along the last axis. [-]

    Raises
    ------
    ParameterError
        If the last step :math:`C_{N-1} = C_1 k^{N-2}` is not above 1 (the
        ratios would stop decreasing).

    Examples
    --------
    >>> r = progressive_ratios(16.0, 1.0, 5, 0.9)
    >>> [round(float(x), 3) for x in r]
    [16.0, 6.831, 3.24, 1.708, 1.0]
    """
    n1, nn, n = _check(lowest, highest, number_of_gears)
    kk = check_positive(k, "k")
    last = (n1 / nn) ** (1.0 / (n - 1)) * kk ** ((n - 2) / 2.0)
    if np.any(last <= 1.0):
        raise ParameterError(
            f"progressive design with k={k!r} and {n} gears makes the last step "
            f"C_{n - 1} = {float(np.min(last)):.3f} <= 1, so the top gears would not "
            f"decrease; raise k towards 1 or use fewer gears",
            "k",
            k,
            "makes the last step <= 1",
        )
    lo, hi = PROGRESSIVE_K_RANGE
    if np.any((kk < lo) | (kk > hi)):
        warnings.warn(
            f"progression factor k={k!r} lies outside the practical range "
            f"{lo} <= k <= {hi} of Eq. (4.58)",
            RangeWarning,
            stacklevel=2,
        )
    c1 = np.asarray(progressive_first_step(n1, nn, n, kk))
    steps = (
        c1[..., None] * kk[..., None] ** np.arange(n - 1)
        if kk.ndim
        else c1[..., None] * kk ** np.arange(n - 1)
    )
    out = ratios_from_steps(n1, steps)
    out[..., -1] = nn
    return out


def equal_dv_ratios(lowest, highest, number_of_gears):
    r"""
    Progressive ratios with equal speed spans :math:`\Delta V`, Eqs. (4.59)–(4.71).

    Shifting at the same engine speed :math:`\omega_H`, gear :math:`i` ends at
    :math:`V_i = r_w\omega_H/n_i` (4.60); equal spans
    :math:`V_{i+1} - V_i` make :math:`1/n_i` an arithmetic series, so

    .. math::

        n_i = \frac{(N-1)\, n_1 n_N}{(N-i)\, n_N + (i-1)\, n_1}

    which gives :math:`n_2 = (N-1)n_1n_N/((N-2)n_N + n_1)` (4.69) and, for
    :math:`N = 5`, Eq. (4.71).

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N`. [-]

    Returns
    -------
    ratios : ndarray
        The :math:`N` ratios along the last axis. [-]

    Examples
    --------
    >>> equal_dv_ratios(4.0, 1.0, 4)
    array([4. , 2. , 1.33333333, 1. ])
    """
    n1, nn, n = _check(lowest, highest, number_of_gears)
    i = np.arange(1, n + 1)
    a = n1[..., None]
    b = nn[..., None]
    return (n - 1) * a * b / ((n - i) * b + (i - 1) * a)


def shift_speed_ratios(lowest, highest, number_of_gears, relative_low_speeds):
    r"""
    Ratios from a prescribed pattern of post-shift engine speeds (Problems 4.7–4.9).

    Upshifting at :math:`\omega_H` from gear :math:`i` at constant vehicle
    speed lands the engine at :math:`\omega_{L,i} = \omega_H/C_i`. Given the
    *shape* of the landing speeds, :math:`\omega_{L,i} = \lambda\,\ell_i`
    (`relative_low_speeds` :math:`\ell_i`), the scale :math:`\lambda` follows
    from :math:`\prod C_i = n_1/n_N`:
    :math:`C_i = (n_1/n_N)^{1/(N-1)}\, \bar\ell / \ell_i` with
    :math:`\bar\ell` the geometric mean of :math:`\ell_i`. Equal
    :math:`\ell_i` give the geometric progression; rising :math:`\ell_i`
    (the ascending :math:`\omega_L` locus of Fig. 4.18) a progressive design.

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N`. [-]
    relative_low_speeds : array_like
        :math:`N-1` positive landing-speed weights, one per upshift. [-]

    Returns
    -------
    ratios : ndarray
        The :math:`N` ratios along the last axis. [-]

    Raises
    ------
    ParameterError
        If the number of weights is not :math:`N-1`.

    Examples
    --------
    >>> shift_speed_ratios(16.0, 1.0, 5, [1, 1, 1, 1])
    array([16.,  8.,  4.,  2.,  1.])
    """
    n1, nn, n = _check(lowest, highest, number_of_gears)
    ell = check_positive(relative_low_speeds, "relative_low_speeds")
    if ell.shape[-1] != n - 1:
        raise ParameterError(
            f"relative_low_speeds needs {n - 1} values (one per upshift), got "
            f"{ell.shape[-1]}"
        )
    gmean = np.exp(np.mean(np.log(ell), axis=-1, keepdims=True))
    steps = (n1 / nn)[..., None] ** (1.0 / (n - 1)) * gmean / ell
    out = ratios_from_steps(n1, steps)
    out[..., -1] = nn
    return out


def two_level_ratios(lowest, highest, number_of_gears, speed_ratio, low_shifts=None):
    r"""
    Ratios with two low engine-speed levels (Problem 4.7).

    The first `low_shifts` upshifts land at :math:`\omega_{L1}`, the others at
    :math:`\omega_{L2} = \beta\,\omega_{L1}` (`speed_ratio` :math:`\beta`), so
    the low-gear steps are :math:`C_1 = \omega_H/\omega_{L1}` and the
    high-gear steps :math:`C_2 = C_1/\beta`, with
    :math:`C_1^{m} C_2^{N-1-m} = n_1/n_N`:
    :math:`C_1 = (n_1/n_N)^{1/(N-1)}\,\beta^{(N-1-m)/(N-1)}`. With
    :math:`\beta = 1` this is the geometric progression (Problem 4.7 (d)).

    The figure of Problem 4.7 did not survive; this is the reading of its
    text ("two low speed levels for the engine") documented in the notes.

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N`. [-]
    speed_ratio : array_like
        :math:`\beta = \omega_{L2}/\omega_{L1}` (> 0). [-]
    low_shifts : int, optional
        Number :math:`m` of upshifts at the lower level; default
        :math:`\lfloor (N-1)/2 \rfloor`. [-]

    Returns
    -------
    ratios : ndarray
        The :math:`N` ratios along the last axis. [-]

    Examples
    --------
    >>> two_level_ratios(16.0, 1.0, 5, 1.0)
    array([16.,  8.,  4.,  2.,  1.])
    """
    n1, nn, n = _check(lowest, highest, number_of_gears)
    m = (n - 1) // 2 if low_shifts is None else int(low_shifts)
    if not 0 <= m <= n - 1:
        raise ParameterError(f"low_shifts must be in 0..{n - 1}, got {low_shifts!r}")
    beta = check_positive(speed_ratio, "speed_ratio")
    ell = (
        np.where(np.arange(n - 1) < m, 1.0, beta[..., None])
        if beta.ndim
        else np.where(np.arange(n - 1) < m, 1.0, beta)
    )
    return shift_speed_ratios(
        n1, nn, n, np.broadcast_to(ell, (*n1.shape, n - 1)) if n1.ndim else ell
    )


def linear_locus_ratios(lowest, highest, number_of_gears, slope):
    r"""
    Ratios whose post-shift engine speeds rise linearly with the gear (Problem 4.8).

    The landing speeds of the upshifts lie on a straight line in the speed
    diagram, :math:`\omega_{L,i} = \omega_{L,1}\,(1 + t\,(i-1))` (`slope`
    :math:`t = \tan\alpha` in relative terms), like the ascending
    :math:`\omega_L` locus of the progressive design (Fig. 4.18). The steps
    then follow from :func:`shift_speed_ratios`; :math:`t = 0` is the
    geometric progression (Problem 4.8 (c)).

    The figures of Problems 4.8–4.9 did not survive; this is the reading of
    their text documented in the notes.

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N`. [-]
    slope : float
        Relative rise :math:`t` of the landing speed per gear (> -1/(N-2)). [-]

    Returns
    -------
    ratios : ndarray
        The :math:`N` ratios along the last axis. [-]

    Raises
    ------
    ParameterError
        If a landing speed would not be positive.

    Examples
    --------
    >>> linear_locus_ratios(16.0, 1.0, 5, 0.0)
    array([16.,  8.,  4.,  2.,  1.])
    """
    n1, nn, n = _check(lowest, highest, number_of_gears)
    ell = 1.0 + float(slope) * np.arange(n - 1)
    if np.any(ell <= 0):
        raise ParameterError(
            f"slope {slope!r} makes a landing speed <= 0 for {n} gears",
            "slope",
            slope,
            f"must be > {-1.0 / max(n - 2, 1):g}",
        )
    if n1.ndim:
        ell = np.broadcast_to(ell, (*n1.shape, n - 1))
    return shift_speed_ratios(n1, nn, n, ell)


# -- the spacing methods, one registry -------------------------------------------
#: Intermediate-gear spacing methods: name → ``f(lowest, highest, number_of_gears,
#: **options)``. The design workflow, the vehicle-file schema (``[design]
#: spacing``) and the CLI choices all read this registry; :func:`spaced_ratios`
#: dispatches through it and also takes a callable ``f(lowest, highest, n)``.
SPACINGS = Registry("spacing method", field="spacing")


@SPACINGS.register("geometric", summary="equal steps, Eq. (4.45)")
def _geometric(lowest, highest, number_of_gears, **_):
    return geometric_ratios(lowest, highest, number_of_gears)


@SPACINGS.register("progressive", summary="steps shrinking by k, Eq. (4.51)")
def _progressive(lowest, highest, number_of_gears, progression_factor=0.9, **_):
    return progressive_ratios(lowest, highest, number_of_gears, progression_factor)


@SPACINGS.register("equal_dv", summary="equal speed spans ΔV between gears")
def _equal_dv(lowest, highest, number_of_gears, **_):
    return equal_dv_ratios(lowest, highest, number_of_gears)


@SPACINGS.register("two_level", summary="landing speeds on two levels (Problem 4.7)")
def _two_level(lowest, highest, number_of_gears, two_level_speed_ratio=1.1, **_):
    return two_level_ratios(lowest, highest, number_of_gears, two_level_speed_ratio)


@SPACINGS.register("linear_locus", summary="landing speeds on a line (Problem 4.8)")
def _linear_locus(lowest, highest, number_of_gears, locus_slope=0.1, **_):
    return linear_locus_ratios(lowest, highest, number_of_gears, locus_slope)


@SPACINGS.register("shift_speeds", summary="a given landing-speed pattern (Problem 4.9)")
def _shift_speeds(lowest, highest, number_of_gears, relative_low_speeds=None, **_):
    if relative_low_speeds is None:
        raise ParameterError(
            "spacing 'shift_speeds' needs relative_low_speeds", "relative_low_speeds",
            None, "is required with spacing='shift_speeds'")
    return shift_speed_ratios(lowest, highest, number_of_gears, relative_low_speeds)


def spaced_ratios(
    lowest,
    highest,
    number_of_gears,
    spacing="geometric",
    progression_factor=0.9,
    two_level_speed_ratio=1.1,
    relative_low_speeds=None,
    locus_slope=0.1,
):
    r"""
    Ratios of all gears between the lowest and highest by a named spacing method.

    Dispatches through :data:`SPACINGS` (sec. 4.3.3 of [1]_: geometric
    Eq. (4.45), progressive Eq. (4.51), equal ΔV, and the landing-speed
    methods of Problems 4.7–4.9); a callable ``spacing(lowest, highest,
    number_of_gears)`` is used as it is, and its ratios are checked.

    Parameters
    ----------
    lowest : array_like
        Lowest-gear ratio :math:`n_1`. [-]
    highest : array_like
        Highest-gear ratio :math:`n_N`. [-]
    number_of_gears : int
        Number of gears :math:`N`. [-]
    spacing : str or callable, default 'geometric'
        A name of :data:`SPACINGS` ('geometric', 'progressive', 'equal_dv',
        'two_level', 'linear_locus', 'shift_speeds') or ``f(lowest, highest, n)``.
    progression_factor : float, default 0.9
        k of 'progressive'. [-]
    two_level_speed_ratio : float, default 1.1
        β of 'two_level'. [-]
    relative_low_speeds : array_like, optional
        Landing-speed weights of 'shift_speeds' (:math:`N-1` values). [-]
    locus_slope : float, default 0.1
        Relative rise t of the landing speed per gear of 'linear_locus'. [-]

    Returns
    -------
    ratios : ndarray
        The :math:`N` ratios along the last axis. [-]

    Raises
    ------
    ParameterError
        If `spacing` is neither a registered name nor a callable, or a
        callable returns ratios that are not finite, positive and strictly
        decreasing along a last axis of length :math:`N`.

    Notes
    -----
    Geometric spacing, Eq. (4.45): :math:`n_i = n_1 C^{1-i}`,
    :math:`C = (n_1/n_N)^{1/(N-1)}`.

    References
    ----------
    .. [1] M. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
       Systems*. Wiley, 2012, ch. 4, sec. 4.3.3.

    Examples
    --------
    >>> spaced_ratios(16.0, 1.0, 5)
    array([16.,  8.,  4.,  2.,  1.])
    >>> import numpy as np
    >>> spaced_ratios(16.0, 1.0, 3, spacing=lambda lo, hi, n: np.geomspace(lo, hi, n))
    array([16.,  4.,  1.])
    """
    method = SPACINGS.resolve(spacing)
    if isinstance(spacing, str):
        return method(
            lowest, highest, number_of_gears, progression_factor=progression_factor,
            two_level_speed_ratio=two_level_speed_ratio,
            relative_low_speeds=relative_low_speeds, locus_slope=locus_slope)
    out = np.asarray(method(lowest, highest, number_of_gears), dtype=float)
    name = getattr(spacing, "__name__", repr(spacing))
    if out.ndim == 0 or out.shape[-1] != number_of_gears:
        raise ParameterError(
            f"spacing {name} must return {number_of_gears} ratios along the last "
            f"axis, got shape {out.shape}", "spacing", spacing,
            f"must return {number_of_gears} ratios")
    if not (np.all(np.isfinite(out)) and np.all(out > 0)
            and np.all(np.diff(out, axis=-1) < 0)):
        raise ParameterError(
            f"spacing {name} must return finite, positive, strictly decreasing "
            f"ratios, got {out.tolist()}", "spacing", spacing,
            "must return finite, positive, strictly decreasing ratios")
    return out
