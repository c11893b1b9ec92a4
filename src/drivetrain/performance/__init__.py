r"""Full-throttle performance with gear shifting (section 4.3.4).

The acceleration measures of Table 4.3 of [1]_ -- 0–100 km/h, the
80–120 km/h overtaking time (Example 4.3.9) and the 0–400 m time -- for one
design or for a million at once.

Model
-----
Within one gear at full throttle the vehicle obeys the autonomous equation

.. math::

    \frac{dv}{dt} = \min\!\Big(\frac{F_i(v) - F_R(v)}{m_{\mathrm{eff},i}},\;
    \frac{F_{T,\max}(v) - F_R(v)}{m}\Big), \qquad
    F_i(v) = \frac{\eta_i n_i T_e(n_i v / r_w)}{r_w},

with the tractive force of Eq. (4.8), the road load
:math:`F_R = m g (f_R\cos\theta + \sin\theta) + c v^2` of Eq. (4.28), the
equivalent mass :math:`m_{\mathrm{eff},i}` that carries the rotating inertias
reflected to the wheels, and the adhesion limit :math:`F_{T,\max}` of the
driven axle(s) with load transfer (Eqs. (4.19)–(4.20), (4.27)). Without
wheel slip the tyres pass :math:`F_x = F_i - (m_{\mathrm{eff},i} - m)\,a`
(the rotating parts are accelerated by the engine side), so the adhesion
limit :math:`F_x \le F_{T,\max}` bounds the acceleration by
:math:`(F_{T,\max} - F_R)/m`, with the vehicle mass. In the engine's terms,
:math:`m_{\mathrm{eff}}\,dv/dt = \min(F_i, F_R + (F_{T,\max} - F_R)
m_{\mathrm{eff}}/m) - F_R`, and the integrals below apply to both branches.
Time and distance in a gear then follow by quadrature in the speed domain
instead of time stepping:

.. math::

    t = \int_{v_a}^{v_b} \frac{m_{\mathrm{eff}}\,dv}{F(v) - F_R(v)}, \qquad
    x = \int_{v_a}^{v_b} \frac{m_{\mathrm{eff}}\,v\,dv}{F(v) - F_R(v)}.

The run starts with a slipping clutch that holds the engine at a launch
speed until the clutch locks, upshifts at a chosen engine speed (or where the
tractive-force curves of successive gears cross), and coasts under the road
load with the torque interrupted during each shift (closed form).

Closed form
-----------
When the full-throttle torque is a polynomial of degree <= 2 in speed (the
chapter's Example 4.3.3 engine; detected automatically by probing the curve)
and the adhesion limit is linear in the aerodynamic load, the net force is a
quadratic :math:`Q(v) = A v^2 + B v + C` on the engine branch and on the
adhesion branch, and

.. math::

    \int_{v_a}^{v_b}\frac{dv}{Q} = \frac{2}{\sqrt\Delta}
    \ln\frac{2M + \sqrt\Delta\,h}{2\sqrt{Q(v_a)Q(v_b)}}, \qquad
    \int_{v_a}^{v_b}\frac{v\,dv}{Q} = \frac{\ln(Q(v_b)/Q(v_a))
    - B\int dv/Q}{2A},

with :math:`h = v_b - v_a`, :math:`2M = 2C + 2A v_a v_b + B(v_a + v_b)`,
:math:`\Delta = B^2 - 4AC` (the :math:`\arctan` form for :math:`\Delta < 0`,
a series where :math:`\Delta h^2/(2M)^2` is small, the exact limits for
:math:`A = 0`), split where the branches cross. Distance targets are solved
by Newton iteration on this closed form. Tables, motors and curves with
declared corners (``torque_breakpoints``) use the Gauss–Legendre quadrature.

References
----------
.. [1] M. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.3.4.
.. [2] T. D. Gillespie, *Fundamentals of Vehicle Dynamics*. Warrendale, PA:
   SAE, 1992, ch. 2 (equivalent mass of the rotating parts).
.. [3] J. Y. Wong, *Theory of Ground Vehicles*, 4th ed. Wiley, 2008, sec. 3.4.

Modules
-------
The package is organised by what the modules hold (layer 1, pure functions
of numpy arrays):

``equations``
    single-equation functions: equivalent mass, tractive force with the
    adhesion cap, the coast during a shift (:func:`coasting_speed`, ...).
``car``
    :func:`~drivetrain.performance.car.build_car`: the designs as validated
    arrays, the forces of a gear and the detection of a quadratic curve.
``closed_form``
    the closed-form integrals
    (:func:`~drivetrain.performance.closed_form.net_force_integrals`).
``quadrature``
    the Gauss–Legendre pieces, meshes graded to a balance speed.
``roots``
    regula falsi, quadratic roots, balance speeds, gear-force crossings.
``shifting``
    the upshift rules (maximum speed, optimal crossing, early upshifts).
``launch``
    the slipping-clutch launch.
``driver``
    the run of all designs at once: segments, events, kick-down.
``results``
    :class:`LaunchResult`, :class:`PerformanceMeasures`, :data:`REASONS`.
``api``
    the public functions re-exported here.
"""

from drivetrain.performance.api import (
    acceleration_performance,
    full_throttle_run,
    gradeability_per_gear,
    optimal_upshift_speeds,
    passing_times_per_gear,
    slipping_clutch_launch,
    time_history,
    top_speeds_per_gear,
    upshift_speeds,
)
from drivetrain.performance.equations import (
    available_tractive_force,
    coasting_distance,
    coasting_speed,
    equivalent_mass,
)
from drivetrain.performance.launch import default_launch_speed
from drivetrain.performance.results import REASONS, LaunchResult, PerformanceMeasures

__all__ = [
    "REASONS",
    "LaunchResult",
    "PerformanceMeasures",
    "acceleration_performance",
    "available_tractive_force",
    "coasting_distance",
    "coasting_speed",
    "default_launch_speed",
    "equivalent_mass",
    "full_throttle_run",
    "gradeability_per_gear",
    "optimal_upshift_speeds",
    "passing_times_per_gear",
    "slipping_clutch_launch",
    "time_history",
    "top_speeds_per_gear",
    "upshift_speeds",
]
