r"""Clutch engagement in closed form: uniform release, energy and efficiency.

Section 4.5.4 of [1]_. With a uniform release the clamp force and the clutch
torque rise linearly with time, Eqs. (4.192)–(4.194), up to the capacity
:math:`T_{max}` (torque constraint, Eq. (4.214)). With a constant engine
torque :math:`T^*` and a constant load torque :math:`T_L` the two speeds are
polynomials in time and the lock-up time, the angles turned and the energies
have closed forms, Eqs. (4.195)–(4.220); Problem 4.22 (efficiency with the
torque limit) is solved here as well.

Symbols: :math:`k = K k_F` is the rate of rise of the clutch torque [N·m/s],
:math:`\omega_0` the initial engine speed, :math:`t_r = T_{max}/k` the time the
torque reaches its limit (the release time), :math:`t_0` the time the plate
starts to turn.

The chapter's rule that rolling resistance cannot drive a vehicle at rest
backwards ("no motive torque, no rolling-resistance torque") is
``hold_at_rest=True`` (default): the plate stays at rest until
:math:`T_c = T_L`, i.e. :math:`t_0 = T_L/k`. ``hold_at_rest=False`` uses
Eq. (4.197) literally from :math:`t = 0` (the plate turns slightly backwards
for :math:`t < T_L/k`); the chapter's 44.7 % of Example 4.5.3 is computed that
way (44.8 % with the rule).

The closed form assumes the vehicle does not roll back at the start
(:math:`T_g \le T_R`) and neglects aerodynamic drag during the launch; where
it does not apply, the row is marked infeasible with a reason and the
simulation (:mod:`drivetrain.dynamics.clutch_engagement`) is needed.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.4.

Modules
-------
The package is organised by concept (layer 1, pure vectorized functions in
SI units); every public name is re-exported here.

``release``
    clamp force and clutch torque of a uniform release (4.192)–(4.196),
    (4.214).
``closed_form``
    lock-up time, angles, energies and efficiency in closed form
    (4.203)–(4.220), Problem 4.22: :func:`uniform_release_engagement`,
    :class:`UniformRelease`.
``histories``
    engine and plate speeds, angles, vehicle acceleration, speed and distance
    over time (4.197)–(4.200), (4.204), (4.209)–(4.211), (4.215)–(4.219).
``energy``
    energy balance and power flow of any engagement (4.181)–(4.189),
    (4.225)–(4.226).
"""

from drivetrain.engagement.closed_form import (
    UniformRelease,
    friction_loss_uniform_release,
    input_energy_uniform_release,
    lockup_time_uniform_release,
    uniform_release_engagement,
)
from drivetrain.engagement.energy import (
    clutch_power,
    clutch_power_from_engine,
    engagement_efficiency,
    friction_power,
    input_energy,
    load_power,
    lockup_energy,
    power_flow_direction,
)
from drivetrain.engagement.histories import (
    clutch_angle_uniform_release,
    clutch_speed_uniform_release,
    engine_angle_uniform_release,
    engine_speed_uniform_release,
    vehicle_acceleration_uniform_release,
    vehicle_distance_uniform_release,
    vehicle_speed_uniform_release,
)
from drivetrain.engagement.release import (
    clutch_force_uniform_release,
    clutch_torque_uniform_release,
    torque_match_force,
    torque_match_time,
    torque_rate,
)

__all__ = [
    "UniformRelease",
    "clutch_angle_uniform_release",
    "clutch_force_uniform_release",
    "clutch_power",
    "clutch_power_from_engine",
    "clutch_speed_uniform_release",
    "clutch_torque_uniform_release",
    "engagement_efficiency",
    "engine_angle_uniform_release",
    "engine_speed_uniform_release",
    "friction_loss_uniform_release",
    "friction_power",
    "input_energy",
    "input_energy_uniform_release",
    "load_power",
    "lockup_energy",
    "lockup_time_uniform_release",
    "power_flow_direction",
    "torque_match_force",
    "torque_match_time",
    "torque_rate",
    "uniform_release_engagement",
    "vehicle_acceleration_uniform_release",
    "vehicle_distance_uniform_release",
    "vehicle_speed_uniform_release",
]
