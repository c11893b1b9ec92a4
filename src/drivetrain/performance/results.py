"""Result containers of the full-throttle batch engine and its reason codes.

:class:`LaunchResult` (the launch from rest until the clutch locks),
:class:`PerformanceMeasures` (what
:func:`~drivetrain.performance.acceleration_performance` returns, one row per
design) and :data:`REASONS`, the codes of ``PerformanceMeasures.reason``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

#: Why a design's run could not be completed (``PerformanceMeasures.reason``).
REASONS = {
    0: "ok",
    1: "the launch force does not overcome the road load at standstill",
    2: "after an upshift the engine speed falls below idle",
    3: "the vehicle coasts to rest during a shift",
    4: "the top speed is reached in a gear below its upshift speed; the run ends "
       "there",
    5: "the clutch never locks: the launch levels off below the lock-up speed; "
       "the run ends there",
}

#: reasons whose run is complete as far as it goes (targets may be reached)
_COMPLETE = (0, 4, 5)


class LaunchResult(NamedTuple):
    """Launch from rest until the clutch locks in first gear (arrays per design).

    Attributes: ``time`` [s], ``distance`` [m], ``speed`` (vehicle speed at
    lock-up) [m/s], ``feasible`` (bool). A detailed clutch-engagement model
    can replace :func:`~drivetrain.performance.slipping_clutch_launch` by
    returning the same fields.
    """

    time: np.ndarray
    distance: np.ndarray
    speed: np.ndarray
    feasible: np.ndarray


class PerformanceMeasures(NamedTuple):
    """Results of :func:`~drivetrain.performance.acceleration_performance` (SI).

    One row per design. Times of targets that are not reached are ``inf`` and the matching
    ``*_reached`` flag is False; nothing is NaN.
    """

    time_to_speed: np.ndarray        #: 0 to `target_speed` [s]
    speed_reached: np.ndarray        #: bool
    time_to_distance: np.ndarray     #: 0 to `target_distance` [s]
    distance_exit_speed: np.ndarray  #: speed at `target_distance` [m/s]
    distance_reached: np.ndarray     #: bool
    passing_time: np.ndarray         #: kick-down passing time [s]
    passing_gear: np.ndarray         #: gear used (1-based), 0 if not possible
    passing_possible: np.ndarray     #: bool
    max_speed_attained: np.ndarray   #: highest speed of the run [m/s]
    upshift_speeds: np.ndarray       #: (N, G-1) vehicle speeds at upshift [m/s]
    lockup_speed: np.ndarray         #: clutch lock-up speed [m/s]
    feasible: np.ndarray             #: bool, False for reasons 1-3
    reason: np.ndarray               #: int code, see REASONS
