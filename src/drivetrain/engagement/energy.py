r"""Energy balance and power flow of a clutch engagement.

Section 4.5.4 of [1]_, for any engagement (closed form or simulated): the
powers of the engine, the clutch plate, the friction and the load,
Eqs. (4.181)–(4.185) and (4.225), the direction of the friction power flow,
Eq. (4.226), the input energy (4.187), the kinetic energy at lock-up (4.188)
and the engagement efficiency (4.186) with the friction loss (4.189).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.4.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import check_positive, scalar_or_array

__all__ = [
    "clutch_power",
    "clutch_power_from_engine",
    "engagement_efficiency",
    "friction_power",
    "input_energy",
    "load_power",
    "lockup_energy",
    "power_flow_direction",
]


def input_energy(engine_inertia, initial_engine_speed, engine_work,
                 driveline_inertia=0.0, initial_clutch_speed=0.0):
    r"""
    Energy put into the clutch system up to lock-up.

    Eq. (4.187) of [1]_: the initial kinetic energy of the flywheel (and of
    the driveline, zero for a launch) plus the engine work
    :math:`\int_0^{t_L} T_e\omega_e\,dt`.

    Parameters
    ----------
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    initial_engine_speed : array_like
        :math:`\omega_{e0}`. [rad/s]
    engine_work : array_like
        :math:`\int T_e\omega_e\,dt`. [J]
    driveline_inertia : array_like, default 0
        :math:`I_d`. [kg·m²]
    initial_clutch_speed : array_like, default 0
        :math:`\omega_{c0}`. [rad/s]

    Returns
    -------
    energy : float or ndarray
        :math:`E_i`. [J]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eq. (4.187) and Example 4.5.5.

    Examples
    --------
    >>> round(input_energy(0.25, 104.72, 9556.2), 1)
    10927.0
    """
    w0 = np.asarray(initial_engine_speed, dtype=float)
    wc0 = np.asarray(initial_clutch_speed, dtype=float)
    return scalar_or_array(
        0.5 * np.asarray(engine_inertia) * w0 * w0
        + 0.5 * np.asarray(driveline_inertia) * wc0 * wc0
        + np.asarray(engine_work, dtype=float)
    )


def lockup_energy(engine_inertia, driveline_inertia, lockup_speed):
    r"""
    Kinetic energy of both sides at lock-up.

    Eq. (4.188) of [1]_: :math:`E_L = \tfrac12 (I_e + I_d)\,\omega_L^2`.

    Parameters
    ----------
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    lockup_speed : array_like
        Common speed :math:`\omega_L` at lock-up. [rad/s]

    Returns
    -------
    energy : float or ndarray
        :math:`E_L`. [J]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eq. (4.188).

    Examples
    --------
    >>> lockup_energy(0.25, 0.75, 100.0)
    5000.0
    """
    w = np.asarray(lockup_speed, dtype=float)
    return scalar_or_array(
        0.5 * (np.asarray(engine_inertia) + np.asarray(driveline_inertia)) * w * w
    )


def engagement_efficiency(input_energy, energy_loss):
    r"""
    Clutch efficiency during engagement.

    Eq. (4.186) of [1]_, as computed in Example 4.5.5:
    :math:`\eta = (E_i - E_{loss})/E_i`.

    Parameters
    ----------
    input_energy : array_like
        :math:`E_i`, Eq. (4.187). [J]
    energy_loss : array_like
        Friction loss :math:`E_{loss}`, Eq. (4.189). [J]

    Returns
    -------
    efficiency : float or ndarray
        :math:`\eta`. [-]

    Raises
    ------
    ParameterError
        If `input_energy` is not positive.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.186)–(4.189).

    Examples
    --------
    >>> round(engagement_efficiency(10929.2, 6044.3), 3)
    0.447
    """
    e_i = check_positive(input_energy, "input_energy")
    return scalar_or_array((e_i - np.asarray(energy_loss, dtype=float)) / e_i)


def clutch_power(clutch_torque, clutch_speed):
    r"""
    Power delivered to the clutch plate.

    Eq. (4.182) of [1]_: :math:`P_c = T_c\,\omega_c`.

    Parameters
    ----------
    clutch_torque : array_like
        Torque on the plate (signed with the slip direction). [N·m]
    clutch_speed : array_like
        Plate speed. [rad/s]

    Returns
    -------
    power : float or ndarray
        :math:`P_c`. [W]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eq. (4.182).

    Examples
    --------
    >>> clutch_power(100.0, 50.0)
    5000.0
    """
    return scalar_or_array(np.asarray(clutch_torque, dtype=float) * clutch_speed)


def friction_power(clutch_torque, engine_speed, clutch_speed):
    r"""
    Power dissipated by the slipping friction faces.

    Eq. (4.183) of [1]_: :math:`P_f = T_c\,|\omega_e - \omega_c|` for the
    magnitude :math:`T_c` of the friction torque; it vanishes at lock-up.

    Parameters
    ----------
    clutch_torque : array_like
        Friction torque magnitude :math:`T_c \ge 0`. [N·m]
    engine_speed : array_like
        Flywheel speed :math:`\omega_e`. [rad/s]
    clutch_speed : array_like
        Plate speed :math:`\omega_c`. [rad/s]

    Returns
    -------
    power : float or ndarray
        :math:`P_f \ge 0`. [W]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eq. (4.183).

    Examples
    --------
    >>> friction_power(100.0, 150.0, 50.0)
    10000.0
    """
    return scalar_or_array(
        np.abs(np.asarray(clutch_torque, dtype=float))
        * np.abs(np.asarray(engine_speed) - np.asarray(clutch_speed))
    )


def load_power(load_torque, clutch_speed):
    r"""
    Power consumed by the external load, :math:`P_l = T_L\,\omega_c`.

    The load term of the energy balance of section 4.5.4 in [1]_.

    Parameters
    ----------
    load_torque : array_like
        Load torque on the plate, Eq. (4.191). [N·m]
    clutch_speed : array_like
        Plate speed. [rad/s]

    Returns
    -------
    power : float or ndarray
        :math:`P_l`. [W]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.5.4, Fig. 4.62.

    Examples
    --------
    >>> load_power(4.2, 100.0)
    420.0
    """
    return scalar_or_array(np.asarray(load_torque, dtype=float) * clutch_speed)


def clutch_power_from_engine(engine_power, friction_power, engine_inertia,
                             engine_speed, engine_acceleration):
    r"""
    Clutch power from the engine side of the power balance.

    Eqs. (4.185) and (4.225) of [1]_: the clutch receives the engine power
    less the friction loss less the rate of change of the flywheel's kinetic
    energy, :math:`P_c = P_e - P_f - I_e\omega_e\dot\omega_e`; a decelerating
    flywheel feeds the clutch, so :math:`P_c` can exceed :math:`P_e`.

    Parameters
    ----------
    engine_power : array_like
        :math:`P_e = T_e\omega_e`, Eq. (4.181). [W]
    friction_power : array_like
        :math:`P_f`, Eq. (4.183). [W]
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    engine_speed : array_like
        :math:`\omega_e`. [rad/s]
    engine_acceleration : array_like
        :math:`\dot\omega_e`. [rad/s²]

    Returns
    -------
    power : float or ndarray
        :math:`P_c`. [W]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.184)–(4.185), (4.225).

    Examples
    --------
    >>> clutch_power_from_engine(6000.0, 2000.0, 0.25, 100.0, -40.0)
    5000.0
    """
    return scalar_or_array(
        np.asarray(engine_power, dtype=float)
        - np.asarray(friction_power)
        - np.asarray(engine_inertia) * np.asarray(engine_speed) * engine_acceleration
    )


def power_flow_direction(engine_speed, clutch_speed):
    r"""
    Direction of the power flow through a slipping clutch.

    Eq. (4.226) of [1]_: friction power flows from the faster disk to the
    slower one, so with :math:`\Delta\omega = \omega_e - \omega_c` the flow is
    engine → driveline for :math:`\Delta\omega > 0` and driveline → engine
    (e.g. a downshift with the engine idling, Problem 4.14) for
    :math:`\Delta\omega < 0`.

    Parameters
    ----------
    engine_speed : array_like
        Flywheel speed :math:`\omega_e`. [rad/s]
    clutch_speed : array_like
        Plate speed :math:`\omega_c`. [rad/s]

    Returns
    -------
    direction : float or ndarray
        +1 engine → driveline, -1 driveline → engine, 0 locked. [-]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eq. (4.226).

    Examples
    --------
    >>> power_flow_direction(104.7, 272.7)
    -1.0
    """
    return scalar_or_array(
        np.sign(np.asarray(engine_speed, dtype=float) - np.asarray(clutch_speed))
    )
