r"""Upshift speeds of the full-throttle run (section 4.3.3.2, Fig. 4.17).

The upshift rules -- at the maximum engine speed, where successive gears'
tractive-force curves cross ('optimal') or at given engine speeds -- and the
early upshift where a gear runs out of pull before the rule's speed.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import check_choice
from drivetrain.exceptions import ParameterError
from drivetrain.performance.car import (
    _cf_net_force,
    _gear_factors,
    _net_force,
    _per_gear,
    _rows,
)
from drivetrain.performance.roots import (
    _balance_speed,
    _crossing,
    _quadratic_balance_speed,
)


def _upshift_engine_speeds(car, shift_speed):
    """Engine speeds of the upshift rule `shift_speed`, (N, G - 1) [rad/s]:
    the maximum engine speed, the crossing of successive gears' tractive
    forces ('optimal') or the given speeds (validated)."""
    nd, ng = car.n.shape
    if isinstance(shift_speed, str):
        check_choice(shift_speed, "shift_speed", ("max_speed", "optimal"))
        if shift_speed == "max_speed" or ng == 1:
            return np.broadcast_to(car.w_max, (nd, max(ng - 1, 0))).copy()
        v = _optimal_crossing(car)
        return v * car.n[:, :-1] / car.r
    w = _per_gear(shift_speed, "shift_speed", (nd, max(ng - 1, 0)))
    if np.any(w <= car.w_idle) or np.any(w > car.w_max * (1 + 1e-12)):
        raise ParameterError(
            "shift_speed must lie above idle_speed and at most max_speed")
    return w


def _optimal_crossing(car, iterations=12):
    """Vehicle speeds where F_i = F_{i+1} (engine curves), else gear i's limit."""
    g_lo = _gear_factors(car, car.n[:, :-1], car.eta[:, :-1], car.m_lock[:, :-1])
    g_hi = _gear_factors(car, car.n[:, 1:], car.eta[:, 1:], car.m_lock[:, 1:])
    lo = car.w_idle / g_hi.ws
    hi = car.w_max / g_lo.ws
    return _crossing(car, g_lo, g_hi, np.minimum(lo, hi), hi, iterations)


def _early_upshifts(car, gears, v_up, coef=None):
    """Upshift earlier where a gear runs out of pull before its upshift speed.

    Where the net force in gear i vanishes below the rule's upshift speed, the
    driver shifts where the next gear's tractive force overtakes (if that is
    below gear i's balance speed); otherwise gear i holds the top speed.

    The one definition of this rule for both batch drivers: `gears` are the
    locked gears (:class:`~drivetrain.performance.car._Gear`, (N, G)), `v_up`
    the rule's upshift speeds (N, G - 1). With `coef`, the closed-form net
    force coefficients (ae, be, ce, aa, ca) per gear of a quadratic torque
    curve, net forces, balance speeds and crossings are evaluated as
    quadratics and their roots; without, by the general force functions and
    regula falsi."""
    n_up = v_up.shape[1]
    if n_up == 0:
        return v_up
    if coef is None:
        net_up = _net_force(car, v_up, gears.columns(slice(None, -1)))
    else:
        net_up = _cf_net_force(v_up, *(x[:, :n_up] for x in coef))
    need = net_up <= 0
    if not np.any(need):
        return v_up
    ri, gi = np.nonzero(need)
    g_a, g_b = gears.entries(ri, gi), gears.entries(ri, gi + 1)
    top = v_up[ri, gi][:, None]
    lo = np.minimum(car.w_idle[ri] / g_b.ws, top)
    if coef is None:
        sub = _rows(car, ri)
        ok = _net_force(sub, lo, g_a) > 0
        v_bal = _balance_speed(sub, lo, top, g_a)
    else:
        sub = car
        entries = [x[ri, gi][:, None] for x in coef]
        ok = _cf_net_force(lo, *entries) > 0
        v_bal = _quadratic_balance_speed(*entries, lo, top)
    v_c = _crossing(sub, g_a, g_b, lo, v_bal, closed_form=coef is not None)
    out = v_up.copy()
    out[ri, gi] = np.where(ok & (v_c < v_bal), v_c, top)[:, 0]
    return out
