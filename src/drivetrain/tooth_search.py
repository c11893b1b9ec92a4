r"""Tooth-number synthesis for transaxle and layshaft boxes (chapter 4.4.1 of [1]_).

Every pair of a box shares the centre distance, so with one module every pair
has the same tooth sum :math:`N`, Eq. (4.85). The searches below enumerate,
in one vectorized numpy pass, every tooth sum, every pinion of every pair
and (layshaft) every constant input pair; keep the pairs free of
interference, Eqs. (4.80)–(4.82); pick for each gear the pair closest to its
target ratio; and attach every module of a standard series whose centre
distance lies inside the limits. Candidates come back ranked by centre
distance (box size), then by the worst relative ratio error — the procedure
the chapter carries out by hand in Tables 4.7 and 4.8.

When nothing survives, the result carries ``reason``: which limit excluded
every combination, with numbers.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.4.1.
"""

from __future__ import annotations

import numpy as np

from drivetrain._registry import Registry
from drivetrain._validation import as_float_array, check_positive
from drivetrain.exceptions import ParameterError
from drivetrain.gear_teeth import maximum_gear_teeth

_EXACT = 1e-9
#: Largest number of array elements a search block holds (memory bound).
_BLOCK_ELEMENTS = 2_000_000


def _common_checks(gear_ratios, modules, min_teeth, max_teeth, max_ratio_error):
    r = check_positive(gear_ratios, "gear_ratios").ravel()
    if r.size == 0:
        raise ParameterError("gear_ratios must hold at least one ratio")
    m = np.unique(check_positive(modules, "modules").ravel())
    if int(min_teeth) != min_teeth or int(max_teeth) != max_teeth:
        raise ParameterError("min_teeth and max_teeth must be whole numbers")
    if not 3 <= min_teeth <= max_teeth:
        raise ParameterError(
            f"tooth range must satisfy 3 <= min_teeth <= max_teeth, got "
            f"{min_teeth}..{max_teeth}"
        )
    tol = float(as_float_array(max_ratio_error, "max_ratio_error"))
    if tol < 0:
        raise ParameterError(f"max_ratio_error must be >= 0, got {max_ratio_error!r}")
    return r, m, int(min_teeth), int(max_teeth), max(tol, _EXACT)


def _pair_valid(pinion, gear, lo, hi, pressure_angle, helix_angle, k):
    """Tooth range and interference (smaller gear as pinion) of external pairs."""
    small = np.minimum(pinion, gear)
    large = np.maximum(pinion, gear)
    in_range = (pinion >= lo) & (pinion <= hi) & (gear >= lo) & (gear <= hi)
    safe_small = np.where(small > 0, small, 1.0)
    limit = maximum_gear_teeth(safe_small, pressure_angle, helix_angle, k)
    return in_range & (large <= limit)


def _best_pair(err, valid, hunt, tol, prefer_hunting, axis):
    """Index of the best pinion along `axis` (closest ratio; hunting if asked)."""
    e = np.where(valid, err, np.inf)
    idx = np.argmin(e, axis=axis)
    if prefer_hunting:
        eh = np.where(valid & hunt & (err <= tol), err, np.inf)
        idx_h = np.argmin(eh, axis=axis)
        has_h = np.isfinite(np.min(eh, axis=axis))
        idx = np.where(has_h, idx_h, idx)
    best = np.take_along_axis(e, np.expand_dims(idx, axis), axis=axis)
    return idx, np.squeeze(best, axis=axis)


def _rank(centre, worst, nonhunting):
    return np.lexsort((nonhunting, worst, np.round(centre, 12)))


def _gear_reasons(best_per_gear, targets, tol):
    """Per-gear message when a gear alone cannot meet the ratio tolerance."""
    msgs = []
    for i, (e, t) in enumerate(zip(best_per_gear, targets, strict=True)):
        if not np.isfinite(e):
            msgs.append(
                f"gear {i + 1} (ratio {t:g}) has no interference-free pair in the "
                "tooth range"
            )
        elif e > tol:
            msgs.append(
                f"gear {i + 1} (ratio {t:g}): closest achievable ratio is off by "
                f"{100 * e:.3g} % > max_ratio_error {100 * tol:.3g} %"
            )
    return msgs


def transaxle_tooth_search(
    gear_ratios,
    modules,
    min_teeth,
    max_teeth,
    min_centre_distance,
    max_centre_distance,
    max_ratio_error,
    pressure_angle,
    helix_angle=0.0,
    addendum_coefficient=1.0,
    prefer_hunting=False,
    max_candidates=50,
):
    r"""
    Ranked tooth numbers of a two-shaft (transaxle) box with a common centre distance.

    Each gear :math:`i` is one pair, driving gear on the input shaft
    (:math:`N_{Pi}`) and driven gear on the output shaft (:math:`N_{Gi}`),
    with ratio :math:`N_{Gi}/N_{Pi}`; all pairs share the centre distance,
    Eqs. (4.83)–(4.85) of [1]_. Every tooth sum and every pinion is
    examined; pairs outside the tooth range or with interference,
    Eqs. (4.80)–(4.82), are excluded (the smaller gear of a pair counts as
    its pinion, so overdrive pairs are checked too).

    Parameters
    ----------
    gear_ratios : array_like
        Target ratio of each gear, > 0. [-]
    modules : array_like
        Admissible (normal) modules, e.g. 1.0, 1.25, … mm. [m]
    min_teeth : int
        Fewest teeth on any gear. [-]
    max_teeth : int
        Most teeth on any gear. [-]
    min_centre_distance : float
        Smallest admissible centre distance. [m]
    max_centre_distance : float
        Largest admissible centre distance (``inf`` for none). [m]
    max_ratio_error : float
        Largest admissible relative ratio error of any gear, ≥ 0 (0 asks for
        exact ratios). [-]
    pressure_angle : float
        (Normal) pressure angle. [rad]
    helix_angle : float, default 0
        Helix angle (0 for spur gears). [rad]
    addendum_coefficient : float, default 1
        Addendum over module :math:`k`. [-]
    prefer_hunting : bool, default False
        Per gear, prefer a hunting-tooth pair (coprime tooth numbers) within
        `max_ratio_error` over a closer non-hunting one.
    max_candidates : int, default 50
        Number of ranked candidates returned. [-]

    Returns
    -------
    result : dict
        ``module`` [m], ``tooth_sum`` [-], ``centre_distance`` [m] of shape
        (k,); ``pinion_teeth``, ``gear_teeth``, ``ratio``, ``ratio_error``
        of shape (k, n_gears); ``worst_ratio_error`` and ``hunting`` (count
        of hunting pairs) of shape (k,); ``feasible_count`` (all feasible
        candidates before truncation), ``examined`` (module × pair
        combinations evaluated) and ``reason`` (None, or why nothing is
        feasible).

    Raises
    ------
    ParameterError
        If a ratio or module is not positive or the tooth range is invalid.

    Notes
    -----
    For tooth sum :math:`N`, module :math:`m_n`:

    .. math:: N_{Gi} = N - N_{Pi}, \quad
              C = \frac{m_n N}{2\cos\psi}, \quad
              \varepsilon_i = \left|\frac{N_{Gi}/N_{Pi}}{n_i} - 1\right|

    Candidates are sorted by :math:`C`, then :math:`\max_i\varepsilon_i`,
    then the number of non-hunting pairs.

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley,
       2012, sec. 4.4.1, Eqs. (4.83)–(4.85) and Problem 4.16.

    Examples
    --------
    Problem 4.16, option 2 (1.925 × 2 with one centre distance, spur 20°):

    >>> import math
    >>> r = transaxle_tooth_search([1.925, 2.0], [1.25e-3, 1.5e-3, 1.75e-3],
    ...     12, 150, 0.1, math.inf, 0.0, math.radians(20))
    >>> float(r["centre_distance"][0]), r["pinion_teeth"][0].tolist()
    (0.102375, [40, 39])
    """
    r, m, lo, hi, tol = _common_checks(
        gear_ratios, modules, min_teeth, max_teeth, max_ratio_error
    )
    psi = float(helix_angle)
    s = np.arange(2 * lo, 2 * hi + 1, dtype=float)[:, None, None]  # (nS,1,1)
    p = np.arange(lo, hi + 1, dtype=float)[None, :, None]  # (1,nP,1)
    g = s - p
    valid = _pair_valid(p, g, lo, hi, pressure_angle, psi, addendum_coefficient)
    ratio = g / p
    err = np.abs(ratio / r[None, None, :] - 1.0)  # (nS,nP,ng)
    hunt = np.gcd(p.astype(np.int64), g.astype(np.int64)) == 1
    valid_b = np.broadcast_to(valid, err.shape)
    hunt_b = np.broadcast_to(hunt, err.shape)
    idx, best = _best_pair(err, valid_b, hunt_b, tol, prefer_hunting, axis=1)
    ok_s = np.all(best <= tol, axis=1)  # (nS,)
    examined = int(m.size * err.size)
    return _finish(
        s[:, 0, 0], ok_s, None, idx, p[0, :, 0], r, m, psi,
        min_centre_distance, max_centre_distance, tol, best, max_candidates,
        examined, layshaft=False,
    )


def layshaft_tooth_search(
    gear_ratios,
    modules,
    min_teeth,
    max_teeth,
    min_centre_distance,
    max_centre_distance,
    max_ratio_error,
    pressure_angle,
    helix_angle=0.0,
    addendum_coefficient=1.0,
    prefer_hunting=False,
    max_candidates=50,
):
    r"""
    Ranked tooth numbers of a three-shaft (layshaft) box, all gears solved together.

    The constant input pair (:math:`N_{P0}` on the input shaft,
    :math:`N_{G0}` on the layshaft) is shared by every gear, and gear
    :math:`i` adds a pair from layshaft (:math:`N_{Pi}`) to output shaft
    (:math:`N_{Gi}`): :math:`n_i = (N_{G0}/N_{P0})(N_{Gi}/N_{Pi})`,
    Eqs. (4.86)–(4.89) of [1]_. All pairs share the centre distance and the
    module, hence the tooth sum, Eq. (4.85). Every tooth sum, every input
    pair and every gear pinion is examined, so the gears are solved in one
    interrelated search, as the chapter requires. Pass direct drive (ratio
    1 through the locked input and output shafts) separately; it needs no
    pair.

    Parameters
    ----------
    gear_ratios : array_like
        Target ratio of each gear that runs through the layshaft, > 0. [-]
    modules : array_like
        Admissible (normal) modules. [m]
    min_teeth : int
        Fewest teeth on any gear. [-]
    max_teeth : int
        Most teeth on any gear. [-]
    min_centre_distance : float
        Smallest admissible centre distance. [m]
    max_centre_distance : float
        Largest admissible centre distance (``inf`` for none). [m]
    max_ratio_error : float
        Largest admissible relative ratio error of any gear, ≥ 0. [-]
    pressure_angle : float
        (Normal) pressure angle. [rad]
    helix_angle : float, default 0
        Helix angle (0 for spur gears). [rad]
    addendum_coefficient : float, default 1
        Addendum over module :math:`k`. [-]
    prefer_hunting : bool, default False
        Per gear, prefer a hunting-tooth pair within `max_ratio_error`.
    max_candidates : int, default 50
        Number of ranked candidates returned. [-]

    Returns
    -------
    result : dict
        As :func:`transaxle_tooth_search`, plus ``input_pinion_teeth`` and
        ``input_gear_teeth`` of shape (k,); ``ratio`` is the overall gear
        ratio :math:`n_i`.

    Raises
    ------
    ParameterError
        If a ratio or module is not positive or the tooth range is invalid.

    Notes
    -----
    .. math:: \varepsilon_i = \left|\frac{N_{G0} N_{Gi}}{N_{P0} N_{Pi}\, n_i}
              - 1\right|, \qquad N_{P0} + N_{G0} = N_{Pi} + N_{Gi} = N

    The work is :math:`O(n_N\, n_{P0}\, n_{P}\, n_{gears})` array elements
    (about 1.4 million for teeth 12–60 and six gears).

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley,
       2012, sec. 4.4.1, Example 4.4.1.

    Examples
    --------
    Example 4.4.1 (low gear 4, helix 25°, normal pressure angle 20°), exact
    ratio, smallest tooth sum with at least 12 teeth per gear (12/24 twice,
    which Eq. (4.80) admits at 25° helix):

    >>> import math
    >>> r = layshaft_tooth_search([4.0], [1e-3], 12, 60, 0.0, math.inf, 0.0,
    ...     math.radians(20), math.radians(25))
    >>> int(r["tooth_sum"][0])
    36
    """
    r, m, lo, hi, tol = _common_checks(
        gear_ratios, modules, min_teeth, max_teeth, max_ratio_error
    )
    psi = float(helix_angle)
    k = addendum_coefficient
    s = np.arange(2 * lo, 2 * hi + 1, dtype=float)  # (nS,)
    t = np.arange(lo, hi + 1, dtype=float)  # (nT,)
    # constant input pair: (nS, nT)
    p0 = t[None, :]
    g0 = s[:, None] - p0
    valid0 = _pair_valid(p0, g0, lo, hi, pressure_angle, psi, k)
    n0 = g0 / p0
    # gear pairs, in blocks of tooth sums to bound memory: (nB, 1, nT, 1)
    pi = t[None, None, :, None]
    per_sum = t.size * t.size * r.size
    block = max(1, _BLOCK_ELEMENTS // per_sum)
    idx_parts, best_parts = [], []
    for start in range(0, s.size, block):
        sb = s[start:start + block]
        gi = sb[:, None, None, None] - pi
        valid_i = _pair_valid(pi, gi, lo, hi, pressure_angle, psi, k)
        ratio = n0[start:start + block, :, None, None] * (gi / pi)  # (nB,nT0,nT,1)
        err = np.abs(ratio / r[None, None, None, :] - 1.0)  # (nB, nT0, nT, ng)
        hunt = np.gcd(pi.astype(np.int64), gi.astype(np.int64)) == 1
        shape = err.shape
        v0 = valid0[start:start + block, :, None, None]
        valid_b = np.broadcast_to(valid_i & v0, shape)
        hunt_b = np.broadcast_to(hunt, shape)
        i_b, b_b = _best_pair(err, valid_b, hunt_b, tol, prefer_hunting, axis=2)
        idx_parts.append(i_b)
        best_parts.append(b_b)
    idx = np.concatenate(idx_parts, axis=0)
    best = np.concatenate(best_parts, axis=0)  # (nS, nT0, ng)
    ok = valid0 & np.all(best <= tol, axis=2)  # (nS, nT0)
    examined = int(m.size * s.size * per_sum)
    return _finish(
        s, ok, (t, valid0, n0), idx, t, r, m, psi, min_centre_distance,
        max_centre_distance, tol, best, max_candidates, examined, layshaft=True,
    )


def _finish(s, ok, lay, idx, teeth, targets, modules, psi, c_min, c_max, tol,
            best, max_candidates, examined, layshaft):
    """Attach modules, apply the centre-distance window, rank and explain."""
    c_min = float(c_min)
    c_max = float(c_max) if np.isfinite(c_max) else np.inf
    cos = np.cos(psi)
    centre = modules[:, None] * s[None, :] / (2.0 * cos)  # (nm, nS)
    in_window = (centre >= c_min - 1e-12) & (centre <= c_max + 1e-12)
    if layshaft:
        full = in_window[:, :, None] & ok[None, :, :]  # (nm, nS, nT0)
        im, i_s, i0 = np.nonzero(full)
        sel = idx[i_s, i0, :]  # (k, ng)
        worst = np.max(best[i_s, i0, :], axis=1) if sel.size else np.zeros(0)
        errs_best = best[i_s, i0, :]
    else:
        full = in_window & ok[None, :]
        im, i_s = np.nonzero(full)
        sel = idx[i_s, :]
        worst = np.max(best[i_s, :], axis=1) if sel.size else np.zeros(0)
        errs_best = best[i_s, :]
    pin = teeth[sel] if sel.size else np.zeros((0, targets.size))
    tsum = s[i_s]
    gear = tsum[:, None] - pin
    mesh = gear / np.where(pin > 0, pin, 1.0)
    out = {
        "module": modules[im],
        "tooth_sum": tsum,
        "centre_distance": centre[im, i_s],
        "pinion_teeth": pin.astype(int),
        "gear_teeth": gear.astype(int),
    }
    if layshaft:
        t, _, n0 = lay
        p0 = t[i0]
        out["input_pinion_teeth"] = p0.astype(int)
        out["input_gear_teeth"] = (tsum - p0).astype(int)
        ratio = n0[i_s, i0][:, None] * mesh
        hunting = np.gcd(out["pinion_teeth"], out["gear_teeth"]) == 1
        hunting_count = np.sum(hunting, axis=1) + (
            np.gcd(out["input_pinion_teeth"], out["input_gear_teeth"]) == 1
        )
        npairs = targets.size + 1
    else:
        ratio = mesh
        hunting_count = np.sum(np.gcd(out["pinion_teeth"], out["gear_teeth"]) == 1,
                               axis=1)
        npairs = targets.size
    out["ratio"] = ratio
    out["ratio_error"] = errs_best
    out["worst_ratio_error"] = worst
    out["hunting"] = hunting_count.astype(int)
    order = _rank(out["centre_distance"], worst, npairs - hunting_count)
    order = order[: int(max_candidates)]
    out = {key: val[order] for key, val in out.items()}
    out["feasible_count"] = int(im.size)
    out["examined"] = examined
    out["reason"] = None if im.size else _reason(
        s, ok, best, targets, tol, centre, c_min, c_max, layshaft, lay
    )
    return out


def _reason(s, ok, best, targets, tol, centre, c_min, c_max, layshaft, lay):
    if layshaft:
        valid0 = lay[1]
        if not np.any(valid0):
            return ("no interference-free constant input pair exists in the tooth "
                    "range")
        per_gear = np.min(np.where(valid0[:, :, None], best, np.inf), axis=(0, 1))
        joint = np.min(np.where(valid0, np.max(best, axis=2), np.inf))
    else:
        per_gear = np.min(best, axis=0)
        joint = np.min(np.max(best, axis=1))
    msgs = _gear_reasons(per_gear, targets, tol)
    if msgs:
        return "ratio limit: " + "; ".join(msgs)
    if not np.any(ok):
        what = "constant input pair and tooth sum" if layshaft else "tooth sum"
        return (
            f"ratio limit: no single {what} gives every gear within "
            f"{100 * tol:.3g} % (best joint error {100 * joint:.3g} %)"
        )
    good_s = ok.any(axis=1) if layshaft else ok
    c = centre[:, good_s]
    return (
        "centre-distance limit: tooth sums that meet the ratios give centre "
        f"distances {1e3 * c.min():.4g}–{1e3 * c.max():.4g} mm with the module "
        f"series, none within [{1e3 * c_min:.4g}, {1e3 * c_max:.4g}] mm"
    )


#: Box layouts and their tooth searches (Fig. 4.22): name → search function
#: with the arguments of :func:`transaxle_tooth_search`. Read by the
#: tooth-number workflow, the box-file schema (``[box] layout``) and the design
#: report.
LAYOUTS = Registry("box layout", field="layout")
LAYOUTS.register("layshaft", layshaft_tooth_search,
                 summary="constant input pair and one pair per gear on a layshaft")
LAYOUTS.register("transaxle", transaxle_tooth_search,
                 summary="two shafts, one pair per gear")
