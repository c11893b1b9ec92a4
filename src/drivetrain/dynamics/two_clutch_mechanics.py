r"""The mechanics of the two-clutch shift: one definition for every integrator.

Pure functions of sections 4.6.3.2–4.6.3.3 of [1]_ in plain arithmetic —
floats and numpy arrays both pass — called by the solve_ivp path and the
batch integrator (:mod:`drivetrain.dynamics.two_clutch`,
:mod:`drivetrain.dynamics.two_clutch_batch`) and compiled as they are by
the single-shift kernel (:mod:`drivetrain.dynamics.two_clutch_kernel`).
The model and its modes are described in :mod:`drivetrain.dynamics.two_clutch`.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, secs. 4.5.2.1, 4.6.3.
"""

from __future__ import annotations

import numpy as np

__all__ = ["EngineTorqueCurve", "energy_terms", "lockup_speed", "two_clutch_rates"]


def two_clutch_rates(te, f0, f1, mu0, mu1, we, wo, ww, phi, je, jo, jw, c0, c1, c2, n0,
                     n1, b0, b1, g0, g1, stiffness, damping, compliant, locked, s0, s1):
    r"""
    Torques, accelerations and power flows of the two-clutch shift in one mode.

    The one definition of the shift's mechanics (module docstring, sections
    4.6.3.2–4.6.3.3 of [1]_): :func:`shift_torques` and :func:`shift_rhs`
    call it for one run or, with arrays, for the rows of the batch
    integrator; the compiled single-shift kernel
    (:mod:`drivetrain.dynamics.two_clutch_kernel`) runs the same function.
    Plain arithmetic only, so floats and arrays both pass.

    Parameters
    ----------
    te : float or ndarray
        Engine torque after the throttle profile, :math:`T_e`. [N·m]
    f0, f1 : float or ndarray
        Clamp forces :math:`F_0, F_1`. [N]
    mu0, mu1 : float or ndarray
        Kinetic friction coefficients at the element slips (ignored for a
        locked element). [-]
    we, wo, ww : float or ndarray
        Engine, output and wheel speeds :math:`\omega_e, \omega_o,
        \omega_w` (:math:`\omega_w` ignored if rigid). [rad/s]
    phi : float or ndarray
        Shaft twist :math:`\varphi` (ignored if rigid). [rad]
    je, jo, jw : float or ndarray
        Inertias :math:`J_e, J_o, J_w`. [kg·m²]
    c0, c1, c2 : float or ndarray
        Road load :math:`T_L = c_0 + c_1\omega + c_2\omega^2` at the output.
        [N·m], [N·m·s], [N·m·s²]
    n0, n1 : float or ndarray
        Overall ratios of the off-going and on-coming elements. [-]
    b0, b1 : float or ndarray
        Torque factors :math:`b_k`. [-]
    g0, g1 : float or ndarray
        Capacity factors :math:`g_k` (faces × radius). [m]
    stiffness, damping : float or ndarray
        :math:`k, c` of the compliance (ignored if rigid). [N·m/rad], [N·m·s/rad]
    compliant : bool
        Whether the output drives the vehicle through the compliance. [-]
    locked : int
        Index of the locked element (0 off-going, 1 on-coming), -1 if none. [-]
    s0, s1 : float or ndarray
        Slip signs of the elements that are not locked (+1, -1; 0 released). [-]

    Returns
    -------
    rates : tuple
        ``(tau0, tau1, ts, tl, dwe, dwo, dww, dphi, pe, pf0, pf1, pl, pd)``:
        engine-side element torques, shaft torque and road load [N·m];
        accelerations [rad/s²]; twist rate [rad/s]; engine, friction
        (per element), road and damper powers [W].

    Notes
    -----
    A slipping element carries :math:`\tau_k = s_k b_k\mu F_k g_k`, Eqs.
    (4.109)–(4.112), (4.119); a locked one the torque that keeps it locked.
    Powers: :math:`P_e = T_e\omega_e`, :math:`P_{fk} = \tau_k\sigma_k`,
    :math:`P_L = T_L\omega_w`, :math:`P_d = c(\omega_o - \omega_w)^2`.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, secs. 4.6.3.2–4.6.3.3.
    """
    tau0 = s0 * b0 * mu0 * f0 * g0
    tau1 = s1 * b1 * mu1 * f1 * g1
    if compliant:
        ts = stiffness * phi + damping * (wo - ww)
        tl = c0 + (c1 + c2 * ww) * ww
        jo_eff = jo
    else:
        ts = c0 + (c1 + c2 * wo) * wo
        tl = ts
        jo_eff = jo + jw
    if locked == 0:
        dwo = (n0 * (te - tau1) + n1 * tau1 - ts) / (jo_eff + n0 * n0 * je)
        dwe = n0 * dwo
        tau0 = te - tau1 - je * dwe
    elif locked == 1:
        dwo = (n1 * (te - tau0) + n0 * tau0 - ts) / (jo_eff + n1 * n1 * je)
        dwe = n1 * dwo
        tau1 = te - tau0 - je * dwe
    else:
        dwe = (te - tau0 - tau1) / je
        dwo = (n0 * tau0 + n1 * tau1 - ts) / jo_eff
    pf0 = 0.0 * we if locked == 0 else tau0 * (we - n0 * wo)
    pf1 = 0.0 * we if locked == 1 else tau1 * (we - n1 * wo)
    if compliant:
        dww = (ts - tl) / jw
        dphi = wo - ww
        pd = damping * dphi * dphi
        pl = tl * ww
    else:
        dww = dwo
        dphi = 0.0 * wo
        pd = 0.0 * wo
        pl = tl * wo
    return tau0, tau1, ts, tl, dwe, dwo, dww, dphi, te * we, pf0, pf1, pl, pd


def lockup_speed(je, jo, n, we, wo):
    r"""
    Common output speed and loss of a plastic lock-up of engine and output.

    Parameters
    ----------
    je : float or ndarray
        Engine inertia :math:`J_e`. [kg·m²]
    jo : float or ndarray
        Output-side inertia :math:`J_o` (with :math:`J_w` if rigid). [kg·m²]
    n : float or ndarray
        Overall ratio of the element that locks. [-]
    we, wo : float or ndarray
        Engine and output speeds just before. [rad/s]

    Returns
    -------
    w_new : float or ndarray
        Output speed after, :math:`(J_e n\omega_e + J_o\omega_o)/(J_e n^2 + J_o)`
        (angular momentum referred to the output kept). [rad/s]
    loss : float or ndarray
        Kinetic energy removed, booked as friction of the element. [J]

    Examples
    --------
    >>> lockup_speed(0.2, 2.0, 10.0, 100.0, 10.0)
    (10.0, 0.0)
    """
    w_new = (je * n * we + jo * wo) / (je * n * n + jo)
    loss = 0.5 * (je * we * we + jo * wo * wo) - 0.5 * (je * n * n + jo) * w_new * w_new
    return w_new, loss


def energy_terms(p, y0, y1):
    r"""
    Terms of the energy balance between two states.

    Parameters
    ----------
    p : ShiftProblem
        Parameters. [-]
    y0, y1 : array_like
        Start and end states, shape (11,) or (11, N). [-]

    Returns
    -------
    terms : dict
        ``engine_work``, ``kinetic_change``, ``road_work``, ``friction``,
        ``compliance`` [J] and ``balance_error`` [-]: the residual of
        :math:`E_e = \Delta E_{kin} + W_L + E_{f0} + E_{f1} + E_d +
        \Delta(\tfrac12 k\varphi^2)` over its largest term.
    """
    def kin(y):
        if p.compliant:
            return 0.5 * (p.je * y[0] ** 2 + p.jo * y[1] ** 2 + p.jw * y[2] ** 2)
        return 0.5 * (p.je * y[0] ** 2 + (p.jo + p.jw) * y[1] ** 2)

    spring = (0.5 * p.stiffness * (y1[3] ** 2 - y0[3] ** 2)) if p.compliant else 0.0 * y1[0]
    ew = y1[4] - y0[4]
    dk = kin(y1) - kin(y0)
    wl = y1[7] - y0[7]
    ef = (y1[5] - y0[5]) + (y1[6] - y0[6])
    comp = spring + (y1[8] - y0[8])
    scale = np.maximum(np.maximum(np.abs(ew), np.abs(dk)),
                       np.maximum(np.maximum(np.abs(wl), np.abs(ef)), 1e-12))
    return {"engine_work": ew, "kinetic_change": dk, "road_work": wl, "friction": ef,
            "compliance": comp, "balance_error": np.abs(ew - dk - wl - ef - comp) / scale}


class EngineTorqueCurve:
    r"""
    Engine torque of a shift: a factor × the full-load curve at the clipped speed.

    ``curve(t, ω_e) = factor · T(clip(ω_e, low, high))``, the form of
    ``engine_torque`` that :func:`~drivetrain.dynamics.two_clutch.simulate_shift`
    also runs on its compiled kernel: `pieces` is the same curve as cubic
    pieces (:class:`~drivetrain.engine.PiecewiseCubic`), which the kernel
    evaluates; calling the object evaluates `torque` itself.

    Parameters
    ----------
    factor : float
        Throttle × efficiency (or any constant factor). [-]
    torque : callable
        Full-load curve ``T(ω)``. [N·m]
    low, high : float
        Speed range the curve is read in (idle, maximum). [rad/s]
    pieces : PiecewiseCubic or None
        `torque` as cubic pieces, or None (the solve_ivp path only). [-]

    Examples
    --------
    >>> from drivetrain.engine import PiecewiseCubic
    >>> c = PiecewiseCubic([100.0, 600.0], [[0.0], [0.0], [0.1], [100.0]])
    >>> law = EngineTorqueCurve(0.9, c, 100.0, 600.0, c)
    >>> float(law(0.0, 300.0)), float(law(0.0, 900.0))
    (108.0, 135.0)
    """

    __slots__ = ("factor", "high", "low", "pieces", "torque")

    def __init__(self, factor, torque, low, high, pieces=None):
        self.factor, self.torque = float(factor), torque
        self.low, self.high, self.pieces = float(low), float(high), pieces

    def __call__(self, t, w):
        """Engine torque [N·m] at time `t` [s] and engine speed `w` [rad/s]."""
        w_c = np.clip(w, self.low, self.high)
        return self.factor * np.asarray(self.torque(w_c), dtype=float) + 0.0 * w
