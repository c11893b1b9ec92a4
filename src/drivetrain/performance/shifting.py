r"""Upshift speeds of the full-throttle run (section 4.3.3.2, Fig. 4.17).

The upshift rules themselves -- at the maximum engine speed, where
successive gears' tractive-force curves cross ('optimal'), at given engine
speeds or any callable -- are defined once in :mod:`drivetrain.shifting.rules`;
this module applies them to the batch designs and adds the early upshift
where a gear runs out of pull before the rule's speed.
"""

from __future__ import annotations

import numpy as np

from drivetrain.performance.car import (
    _cf_net_force,
    _net_force,
    _rows,
)
from drivetrain.performance.roots import (
    _balance_speed,
    _crossing,
    _quadratic_balance_speed,
)
from drivetrain.shifting import rules


def _upshift_engine_speeds(car, shift_speed):
    """Engine speeds (N, G - 1) of the upshift rule `shift_speed` [rad/s],
    from its one definition (:func:`drivetrain.shifting.rules.upshift_engine_speeds`:
    a registered name, a fixed speed or a callable rule)."""
    return rules.upshift_engine_speeds(_shift_context(car), shift_speed)


def _shift_context(car):
    """What a shift rule sees of the batch designs."""
    return rules.ShiftContext(car.n, car.eta, car.r, car.w_idle, car.w_max, car.torque)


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
